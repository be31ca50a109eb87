// Impulse responses (DESIGN §6.3): the first peak at each microphone is the path delay, band
// energies match the path gains, and the diffuse tail decays as Eyring says.
#include "sim/impulse_response.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <numeric>

#include "core/propagation_paths.h"
#include "scenarios/room_builder.h"
#include "sim/fft.h"
#include "sim/mic_array.h"
#include "sim/room_acoustics.h"
#include "tests/sim/signal_test_util.h"

namespace diffloc {
namespace {

using testing::BandPart;
using testing::DirectPath;
using testing::kFs;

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
  EXPECT_NEAR(10 * std::log10(early / n0 / (4 * std::numbers::pi * 343.0 / (r.volume_m3 * kFs))),
              0.0, 1.5);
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

// The split a renderer uses: the early part plus the tail is the whole response, sample for
// sample, and the early part ends with the paths (it does not carry the tail's 2 s).
TEST(RoomImpulseResponder, EarlyPartPlusTailIsTheWholeResponse) {
  const Mesh mesh = BuildRoomMesh(PaperRoom());
  const RoomAcoustics room = ComputeRoomAcoustics(mesh, 343.0);
  const PathFinder finder(mesh);
  const auto paths = finder.Find(Vec3(3.5, 5.4, 1.2), Vec3(3.5, 1.4, 0.6));
  ASSERT_FALSE(paths.empty());
  const MicArray array = MicArray::Cube(0.3);
  const Eigen::Quaterniond yaw(Eigen::AngleAxisd(0.4, Vec3::UnitZ()));
  const RoomImpulseResponder responder(array, room, {}, 17);
  const ArrayImpulseResponse whole = responder(paths, yaw);
  const ArrayImpulseResponse early = responder.Early(paths, yaw);
  const ArrayImpulseResponse& tail = responder.Tail();
  ASSERT_EQ(tail.mics.size(), static_cast<std::size_t>(array.size()));
  ASSERT_EQ(early.lead, whole.lead);
  EXPECT_EQ(tail.lead, 0);
  double last = 0;
  for (const PropagationPath& p : paths) last = std::max(last, p.delay_s);
  // Early: as long as the last path plus its filter and the array's spread, not the tail.
  EXPECT_LT(early.length(), static_cast<std::size_t>((last + 0.01) * kFs) + 1024 + 1);
  EXPECT_GT(whole.length(), 10 * early.length());
  double peak = 0, worst = 0;
  for (int m = 0; m < array.size(); ++m)
    for (std::size_t n = 0; n < whole.length(); ++n) {
      const double e = n < early.length() ? early.mics[m][n] : 0.0;
      const long long t = static_cast<long long>(n) - whole.lead;  // the tail's own index
      const double d = t >= 0 && t < static_cast<long long>(tail.length()) ? tail.mics[m][t] : 0.0;
      peak = std::max(peak, std::abs(whole.mics[m][n]));
      worst = std::max(worst, std::abs(e + d - whole.mics[m][n]));
    }
  EXPECT_GT(peak, 0.0);
  EXPECT_LT(worst, 1e-12 * peak);
}

TEST(ImpulseResponse, DefaultOptionsAreValid) {
  std::string why;
  EXPECT_TRUE(ImpulseResponseOptions{}.IsValid(&why)) << why;
}

}  // namespace
}  // namespace diffloc
