// Known answers of the signal-level front end (issue 5): free-field SRP-PHAT, impulse-response
// delays and band energies, Eyring's decay time, and the pieces under them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numeric>
#include <random>

#include "scenarios/room_builder.h"
#include "sim/array_signal.h"
#include "sim/band_spectrum.h"
#include "sim/fft.h"
#include "sim/impulse_response.h"
#include "sim/mic_array.h"
#include "sim/propagation_paths.h"
#include "sim/room_acoustics.h"
#include "sim/source_waveform.h"
#include "sim/sphere_grid.h"
#include "sim/srp_phat.h"

namespace diffloc {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kFs = 16000;

double AngleDeg(const Vec3& a, const Vec3& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180.0 / kPi;
}

// A single loss-free path from `source` to the origin.
PropagationPath DirectPath(const Vec3& source, double c = kDefaultSpeedOfSound) {
  PropagationPath p;
  p.kind = "direct";
  p.points = {source, Vec3::Zero()};
  p.length_m = source.norm();
  p.delay_s = p.length_m / c;
  p.arrival_dir = source.normalized();
  for (int b = 0; b < kNumBands; ++b)
    p.gain[b] = std::polar(1.0 / p.length_m, -Wavenumber(b, c) * p.length_m);
  return p;
}

// Schroeder's backward integral in dB of the summed energy of several responses (an ensemble,
// like the 8 microphones), and T60 from a line fitted between `from` and `to` dB.
double SchroederT60(const std::vector<std::vector<double>>& hs, double fs, double from_db,
                    double to_db) {
  const std::size_t length = hs.front().size();
  std::vector<double> energy(length);
  double sum = 0;
  for (std::size_t i = length; i-- > 0;) {
    for (const auto& h : hs) sum += h[i] * h[i];
    energy[i] = sum;
  }
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (std::size_t i = 0; i < length; ++i) {
    const double db = 10 * std::log10(energy[i] / energy[0]);
    if (db > from_db || db < to_db) continue;
    const double t = i / fs;
    sx += t, sy += db, sxx += t * t, sxy += t * db, ++n;
  }
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);  // dB per second
  return -60.0 / slope;
}

// The band-b part of x: crossover weights M_b, as the simulator splits bands, or with
// `third_octave` only the third of an octave around the centre (where band b's own decay
// dominates: between centres the tail crossfades two bands' decays).
std::vector<double> BandPart(const std::vector<double>& x, int band, double fs,
                             bool third_octave = false) {
  RealFft fft(RealFft::NextPowerOfTwo(2 * static_cast<int>(x.size())));  // no circular wrap
  std::vector<std::complex<double>> X;
  fft.Forward(x, &X);
  const double edge = std::pow(2.0, 1.0 / 6.0);
  for (int k = 0; k < fft.bins(); ++k) {
    const double f = k * fs / fft.size();
    X[k] *= third_octave ? (f >= kBandCentresHz[band] / edge && f < kBandCentresHz[band] * edge)
                         : BandWeight(band, f);
  }
  std::vector<double> y;
  fft.Inverse(X, &y);
  y.resize(x.size());
  return y;
}

TEST(BandSpectrum, CrossoversSumToOneAndInterpolationHitsTheCentres) {
  for (double f = 1; f < 20000; f *= 1.013) {
    double s = 0;
    for (int b = 0; b < kNumBands; ++b) s += std::pow(BandWeight(b, f), 2);
    EXPECT_NEAR(s, 1.0, 1e-12) << f;
  }
  BandArray v = {1, 2, 3, 4, 5, 6, 7, 8};
  for (int b = 0; b < kNumBands; ++b)
    EXPECT_NEAR(InterpolateBands(v, kBandCentresHz[b]), v[b], 1e-12);
  EXPECT_NEAR(InterpolateBands(v, 20), 1, 1e-12);
  EXPECT_NEAR(InterpolateBands(v, 12000), 8, 1e-12);
  EXPECT_NEAR(InterpolateBands(v, 1000 * std::sqrt(2.0)), 5.5, 1e-12);
  EXPECT_NEAR(InterpolateBands(v, 1000 * std::pow(2.0, 0.3)), 5.0, 1e-12);  // the plateau
  EXPECT_NEAR(LinearInterpolateBands(v, 1000 * std::pow(2.0, 0.3)), 5.3, 1e-12);
}

TEST(SphereGrid, IcosahedralLevelFourHas2562EvenlySpreadDirections) {
  const SphereGrid g = SphereGrid::Icosahedral(4);
  ASSERT_EQ(g.directions.size(), 2562u);
  int fives = 0;
  double worst_gap = 0;
  for (std::size_t i = 0; i < g.directions.size(); ++i) {
    EXPECT_NEAR(g.directions[i].norm(), 1.0, 1e-12);
    ASSERT_TRUE(g.neighbours[i].size() == 5 || g.neighbours[i].size() == 6);
    fives += g.neighbours[i].size() == 5;
    for (int j : g.neighbours[i])
      worst_gap = std::max(worst_gap, AngleDeg(g.directions[i], g.directions[j]));
  }
  EXPECT_EQ(fives, 12);  // the icosahedron's own vertices
  EXPECT_LT(worst_gap, 5.0);
  EXPECT_GT(worst_gap, 3.0);
}

TEST(RoomAcoustics, ShoeboxVolumeSurfaceAndEyring) {
  BoxRoom room;
  room.size = Vec3(6, 5, 3);
  room.floor_material = room.wall_material = room.ceiling_material = "plaster";
  const RoomAcoustics r = ComputeRoomAcoustics(BuildRoomMesh(room), 343.0);
  EXPECT_NEAR(r.volume_m3, 90.0, 1e-9);
  EXPECT_NEAR(r.surface_m2, 126.0, 1e-9);
  EXPECT_FALSE(r.volume_from_bounds);
  const Material* plaster = FindMaterial("plaster");
  for (int b = 0; b < kNumBands; ++b) {
    EXPECT_NEAR(r.mean_absorption[b], plaster->absorption[b], 1e-12);
    EXPECT_NEAR(r.t60_s[b], 0.161 * 90 / (-126 * std::log(1 - plaster->absorption[b])),
                0.002 * r.t60_s[b]);
  }
  // An obstacle takes its volume from the air and adds its faces.
  room.obstacles.push_back({{3, 2.5}, {1, 1, 1}, "plaster"});
  const RoomAcoustics with = ComputeRoomAcoustics(BuildRoomMesh(room), 343.0);
  EXPECT_NEAR(with.volume_m3, 89.0, 1e-9);
  EXPECT_NEAR(with.surface_m2, 126.0 + 4.0, 1e-9);  // 4 sides + top − the floor under it
}

TEST(DiffuseTail, SchroederDecayMatchesEyringWithinTenPercent) {
  // A furnished room's absorption (carpet, wood panels): T60 0.4–1.6 s, inside the 2 s response.
  BoxRoom room;
  room.size = Vec3(6, 5, 3);
  room.floor_material = "carpet";
  room.wall_material = "wood";
  const RoomAcoustics r = ComputeRoomAcoustics(BuildRoomMesh(room), 343.0);
  ImpulseResponseOptions options;
  std::vector<std::vector<double>> tails;
  for (std::uint64_t seed = 1; seed <= 8; ++seed)
    tails.push_back(DiffuseTail(r, static_cast<std::size_t>(2.0 * kFs), options, seed));
  const std::vector<double>& tail = tails.front();
  // The level at t = 0 is that of the image-source density: E[h²] = 4πc/(V fs) per sample.
  double early = 0;
  const int n0 = 160;  // first 10 ms
  for (int i = 0; i < n0; ++i) early += tail[i] * tail[i];
  EXPECT_NEAR(10 * std::log10(early / n0 / (4 * kPi * 343.0 / (r.volume_m3 * kFs))), 0.0, 1.5);
  for (int b = 2; b <= 6; ++b) {  // 250 Hz … 4 kHz
    std::vector<std::vector<double>> parts;
    for (const auto& t : tails) parts.push_back(BandPart(t, b, kFs, true));
    const double t60 = SchroederT60(parts, kFs, -5, -25);
    std::printf("T60 %5.0f Hz: Schroeder %.3f s, Eyring %.3f s\n", kBandCentresHz[b], t60,
                r.t60_s[b]);
    EXPECT_NEAR(t60 / r.t60_s[b], 1.0, 0.10)
        << "band " << kBandCentresHz[b] << " Hz: " << t60 << " s vs Eyring " << r.t60_s[b] << " s";
  }
}

TEST(ImpulseResponse, FirstPeakAtEachMicrophoneIsThePathDelay) {
  const MicArray array = MicArray::Cube(0.3);
  const Eigen::Quaterniond yaw(Eigen::AngleAxisd(0.7, Vec3::UnitZ()));
  for (const Vec3& s : {Vec3(3.1, 1.2, 0.4), Vec3(-1.5, 2.2, -0.8), Vec3(0.2, -4.0, 1.9)}) {
    const PropagationPath path = DirectPath(s);
    const ArrayImpulseResponse ir = PathImpulseResponses({path}, array, yaw, {});
    for (int m = 0; m < array.size(); ++m) {
      const std::vector<double>& h = ir.mics[m];
      const std::size_t peak =
          std::max_element(h.begin(), h.end(),
                           [](double a, double b) { return std::abs(a) < std::abs(b); }) -
          h.begin();
      const double expected = MicrophoneDelay(path, yaw * array.positions[m], 343.0) * kFs;
      EXPECT_LE(std::abs(static_cast<double>(peak) - ir.lead - expected), 1.0) << m;
      // The plane wave reaches the microphone nearer the source first.
      EXPECT_NEAR(expected / kFs, (s.norm() - s.normalized().dot(yaw * array.positions[m])) / 343.0,
                  1e-12);
    }
  }
}

// Mean |H(f)|² over each octave band [f_b/√2, f_b√2] below Nyquist, from a zero-padded
// transform of h.
BandArray BandPowerDb(const std::vector<double>& h, double fs) {
  RealFft fft(RealFft::NextPowerOfTwo(static_cast<int>(h.size()) * 4));
  std::vector<std::complex<double>> H;
  fft.Forward(h, &H);
  BandArray out{};
  for (int b = 0; b < kNumBands; ++b) {
    double sum = 0;
    int n = 0;
    for (int k = 1; k < fft.bins(); ++k) {
      const double f = k * fs / fft.size();
      if (f < kBandCentresHz[b] / std::sqrt(2.0) || f >= kBandCentresHz[b] * std::sqrt(2.0))
        continue;
      sum += std::norm(H[k]);
      ++n;
    }
    out[b] = 10 * std::log10(sum / n);
  }
  return out;
}

TEST(ImpulseResponse, BandEnergiesMatchThePathGainsOfThePaperRoom) {
  const Mesh mesh = BuildRoomMesh(PaperRoom());
  const PathFinder finder(mesh);
  const auto paths = finder.Find(Vec3(3.5, 5.4, 1.2), Vec3(3.5, 1.4, 0.6));
  ASSERT_FALSE(paths.empty());
  MicArray one;
  one.positions = {Vec3::Zero(), Vec3(0.3, 0, 0)};
  int checked = 0;
  double worst = 0;
  for (const PropagationPath& p : paths) {
    if (p.order > 2) continue;
    const ArrayImpulseResponse ir =
        PathImpulseResponses({p}, one, Eigen::Quaterniond::Identity(), {});
    const BandArray measured = BandPowerDb(ir.mics[0], kFs);
    const BandArray expected = p.GainDb();
    for (int b = 0; b < kNumBands; ++b) {
      worst = std::max(worst, std::abs(measured[b] - expected[b]));
      EXPECT_NEAR(measured[b], expected[b], 0.5) << p.kind << " band " << kBandCentresHz[b];
    }
    ++checked;
  }
  EXPECT_GT(checked, 5);
  RecordProperty("worst_band_error_db", std::to_string(worst));
}

TEST(ArraySignals, StaticSceneIsAnExactConvolution) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> gauss;
  std::vector<double> source(9000, 0.0);
  for (std::size_t i = 1000; i < 6000; ++i) source[i] = gauss(rng);
  auto ir = std::make_shared<ArrayImpulseResponse>();
  ir->lead = 5;
  ir->mics.assign(2, std::vector<double>(300, 0.0));
  for (int m = 0; m < 2; ++m)
    for (int i = 0; i < 300; ++i) ir->mics[m][i] = gauss(rng) * std::exp(-i / 50.0);
  int calls = 0;
  const Channels out = RenderArraySignals(source, kFs, 2, 0.05, [&](double) {
    ++calls;
    return ir;
  });
  for (int m = 0; m < 2; ++m)
    for (std::size_t n = 0; n < source.size(); n += 37) {
      double direct = 0;
      for (int i = 0; i < 300; ++i) {
        const long long j = static_cast<long long>(n) - (i - ir->lead);
        if (j >= 0 && j < static_cast<long long>(source.size())) {
          direct += ir->mics[m][i] * source[j];
        }
      }
      ASSERT_NEAR(out[m][n], direct, 1e-9) << m << " " << n;
    }
  // Only blocks that overlap the sound were asked for: 5000 samples = 6.25 blocks of 800.
  EXPECT_LE(calls, 9);
  EXPECT_GE(calls, 7);
}

TEST(SourceWaveform, ClapIsCalibratedSilentBetweenBurstsAndPeaksAt2kHz) {
  SignalClass clap;
  ASSERT_TRUE(FindSignalClass("clap", &clap));
  const Activity activity(SignalKind::kClap, 3.0, ActivityOptions{}, 1);
  const std::vector<double> x = ClapWaveform(activity, clap, 3.0, kFs, 5);
  double active = 0, quiet = 0;
  std::size_t n_active = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (activity.Active(i / kFs)) {
      active += x[i] * x[i];
      ++n_active;
    } else {
      quiet += x[i] * x[i];
    }
  }
  EXPECT_NEAR(10 * std::log10(active / n_active / (20e-6 * 20e-6)), clap.level_db, 0.01);
  EXPECT_EQ(quiet, 0.0);
  BandArray band{};
  for (int b = 0; b < kNumBands; ++b) {
    for (double v : BandPart(x, b, kFs)) band[b] += v * v;
  }
  EXPECT_EQ(std::max_element(band.begin(), band.end()) - band.begin(), 5);  // 2 kHz
  EXPECT_EQ(x, ClapWaveform(activity, clap, 3.0, kFs, 5));
  EXPECT_NE(x, ClapWaveform(activity, clap, 3.0, kFs, 6));
}

TEST(SourceWaveform, SpeechHasAMalePitchAndPauses) {
  SignalClass speech;
  ASSERT_TRUE(FindSignalClass("speech_male", &speech));
  const Activity activity(SignalKind::kSpeechMale, 6.0, ActivityOptions{}, 2);
  const std::vector<double> x = SpeechWaveform(activity, speech, 6.0, kFs, 2);
  // Pitch from the autocorrelation of 100 ms in the middle of the first spurt.
  const auto [a, b] = activity.intervals().front();
  const std::size_t mid = static_cast<std::size_t>((a + b) / 2 * kFs), len = 1600;
  double best = -1;
  int best_lag = 0;
  for (int lag = static_cast<int>(kFs / 400); lag <= static_cast<int>(kFs / 60); ++lag) {
    double r = 0;
    for (std::size_t i = mid; i < mid + len; ++i) r += x[i] * x[i + lag];
    if (r > best) best = r, best_lag = lag;
  }
  const double f0 = kFs / best_lag;
  EXPECT_GT(f0, 85);
  EXPECT_LT(f0, 135);
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!activity.Active(i / kFs)) {
      ASSERT_EQ(x[i], 0.0) << i / kFs;
    }
  }
}

TEST(SensorNoise, LevelAndEqualEnergyPerOctave) {
  Channels c(2, std::vector<double>(32000, 0.0));
  AddSensorNoise(35.0, kFs, 9, &c);
  for (const auto& ch : c) {
    double e = 0;
    for (double v : ch) e += v * v;
    EXPECT_NEAR(10 * std::log10(e / ch.size() / (20e-6 * 20e-6)), 35.0, 0.01);
  }
  BandArray band{};
  for (int b = 1; b < kNumBands - 1; ++b)
    for (double v : BandPart(c[0], b, kFs)) band[b] += v * v;
  for (int b = 2; b < kNumBands - 1; ++b) EXPECT_NEAR(10 * std::log10(band[b] / band[1]), 0.0, 1.0);
  EXPECT_NE(c[0], c[1]);
}

// Free field, one source, no noise: the strongest direction of every active hop.
TEST(SrpPhat, FreeFieldStrongestDirectionWithinThreeDegrees) {
  const MicArray array = MicArray::Cube(0.3);
  SrpPhat srp(array, kFs, {});
  SignalClass clap;
  ASSERT_TRUE(FindSignalClass("clap", &clap));
  const double duration = 2.0;
  const Activity activity(SignalKind::kClap, duration, ActivityOptions{}, 1);
  const std::vector<double> x = ClapWaveform(activity, clap, duration, kFs, 3);
  std::vector<double> errors;
  for (double elevation : {-30.0, 0.0, 20.0, 50.0})
    for (double azimuth : {0.0, 37.0, 90.0, 155.0, 230.0, 300.0}) {
      const double el = elevation * kPi / 180, az = azimuth * kPi / 180;
      const Vec3 u(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
      const PropagationPath path = DirectPath(3.0 * u);
      auto ir = std::make_shared<ArrayImpulseResponse>(
          PathImpulseResponses({path}, array, Eigen::Quaterniond::Identity(), {}));
      const Channels ch =
          RenderArraySignals(x, kFs, array.size(), 0.05, [&](double) { return ir; });
      int hops = 0, good = 0;
      for (long long h = 0; (h + 1) * 128 <= static_cast<long long>(x.size()); ++h) {
        // Active: the frame's last hop holds sound that left the source during a burst.
        const double t = ((h + 1) * 128 - 64) / kFs - path.delay_s;
        if (!activity.Active(t)) continue;
        const auto found = srp.Hop(ch, h);
        const double e = AngleDeg(found.front().direction, u);
        errors.push_back(e);
        ++hops;
        good += e <= 3.0;
      }
      ASSERT_GT(hops, 10);
      EXPECT_GE(good, 0.95 * hops) << "azimuth " << azimuth << " elevation " << elevation;
    }
  std::sort(errors.begin(), errors.end());
  RecordProperty("median_error_deg", std::to_string(errors[errors.size() / 2]));
  RecordProperty("p95_error_deg", std::to_string(errors[errors.size() * 95 / 100]));
  std::printf(
      "free-field SRP-PHAT, 8-mic 0.3 m cube: median %.2f°, 95th %.2f°, max %.2f° over %zu hops\n",
      errors[errors.size() / 2], errors[errors.size() * 95 / 100], errors.back(), errors.size());
}

}  // namespace
}  // namespace diffloc
