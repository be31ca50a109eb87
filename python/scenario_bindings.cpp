// diffloc's Python module: scenarios and their simulation, observations (ODAS SSL) and the front
// ends that hear a recording (`doa`).
#include <pybind11/stl.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "bench/cli/array_spec.h"
#include "core/error.h"
#include "core/normal_orientation.h"
#include "core/odas_reader.h"
#include "python/bindings.h"
#include "python/tables.h"
#include "scenarios/recording_front_end.h"
#include "scenarios/scenario.h"
#include "scenarios/scenario_grid.h"
#include "scenarios/simulation.h"
#include "sim/array_recording.h"
#include "sim/hop_stream.h"
#include "sim/odas_writer.h"

namespace diffloc::python {
namespace {

PyObservations FromFrames(const Observations& observed, double hop_s, int slots) {
  return PyObservations{WriteOdasSsl(observed.Frames(), slots), hop_s};
}

// What a scenario's simulation gives a Python caller.
struct PySimulation {
  PyObservations observations;
  py::array_t<double> poses;
  PyTruth truth;
  py::object audio = py::none();  // M × N float32, pascals
  py::object fs = py::none();
  py::array_t<double> mics;  // 3 × M, the array's frame
  double snr_db = std::numeric_limits<double>::quiet_NaN();
};

py::array_t<double> MicsArray(const MicArray& array) {
  double* data = nullptr;
  py::array_t<double> out = NewMatrix(3, array.positions.size(), &data);
  const std::size_t m = array.positions.size();
  for (std::size_t j = 0; j < m; ++j)
    for (int i = 0; i < 3; ++i) data[i * m + j] = array.positions[j][i];
  return out;
}

MicArray MicsFromPython(const py::object& mics) {
  if (py::isinstance<py::str>(mics)) return ArrayFromCommandLine(mics.cast<std::string>(), "");
  const py::array_t<double, py::array::c_style | py::array::forcecast> a =
      py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(mics);
  if (!a || a.ndim() != 2 || a.shape(0) != 3)
    throw InputError("mics: expected 'cube', 'cube:SIDE' or a 3 × M array of positions (m)");
  MicArray array;
  const auto v = a.unchecked<2>();
  for (py::ssize_t j = 0; j < a.shape(1); ++j)
    array.positions.emplace_back(v(0, j), v(1, j), v(2, j));
  std::string why;
  if (!array.IsValid(&why)) throw InputError("mics: " + why);
  return array;
}

// The M × N recording as the front end's channels (one conversion to double, no other copy).
template <typename T>
Channels ChannelsOf(const py::array& audio) {
  const auto a = audio.unchecked<T, 2>();
  Channels channels(static_cast<std::size_t>(a.shape(0)),
                    std::vector<double>(static_cast<std::size_t>(a.shape(1))));
  for (py::ssize_t c = 0; c < a.shape(0); ++c)
    for (py::ssize_t i = 0; i < a.shape(1); ++i) channels[c][i] = a(c, i);
  return channels;
}

// srp-phat or gcc-phat on an M × N array at the front end's rate, hop by hop (sim/hop_stream.h),
// with PrepareArrayRecording's checks: what the whole recording would give, byte for byte. Only
// a block of the array is converted to double at a time, whatever its dtype.
PyObservations HearInBlocks(const py::array& audio, const std::string& kind,
                            const FrontEndContext& context) {
  const py::ssize_t m = audio.shape(0), n = audio.shape(1);
  RecordingChecks checks("audio");
  checks.CheckChannels(static_cast<int>(m), context.array.size());
  std::string text;
  const int slots = context.srp.max_directions;
  HopStream stream(kind, context, [&](const OdasFrame& f) { text += WriteOdasSsl({f}, slots); });
  std::vector<double> block;
  constexpr py::ssize_t kBlock = 1 << 14;
  for (py::ssize_t at = 0; at < n; at += kBlock) {
    const py::ssize_t frames = std::min(kBlock, n - at);
    const py::slice columns(at, at + frames, 1);
    const auto part = py::array_t<double, py::array::forcecast>::ensure(
        audio[py::make_tuple(py::slice(0, m, 1), columns)]);
    const auto a = part.unchecked<2>();
    block.resize(static_cast<std::size_t>(frames * m));
    for (py::ssize_t i = 0; i < frames; ++i)
      for (py::ssize_t c = 0; c < m; ++c) block[static_cast<std::size_t>(i * m + c)] = a(c, i);
    checks.Samples(block.data(), static_cast<std::size_t>(frames), static_cast<int>(m));
    py::gil_scoped_release release;
    stream.Feed(block.data(), static_cast<std::size_t>(frames));
  }
  checks.CheckNotSilent();
  return PyObservations{text, context.srp.hop / context.sample_rate_hz};
}

PyObservations Doa(const py::array& audio, double fs, const py::object& mics, bool onset,
                   const std::optional<std::string>& frontend, const py::object& settings,
                   double temperature_c) {
  if (onset && frontend && *frontend != "onset")
    throw InputError("doa: onset=True is frontend='onset': not with frontend='" + *frontend + "'");
  if (!(temperature_c >= -49 && temperature_c <= 59))
    throw InputError("temperature_c: must be in [-49, 59] °C");
  // settings: the `frontend:` section as a dict (JSON is YAML), or YAML text holding it.
  std::string text;
  if (py::isinstance<py::dict>(settings)) {
    py::dict wrapped;
    wrapped["frontend"] = settings;
    text = py::module_::import("json").attr("dumps")(wrapped).cast<std::string>();
  } else if (!settings.is_none()) {
    text = settings.cast<std::string>();
  }
  const RecordingFrontEnd front_end = ResolveRecordingFrontEnd(
      text, settings.is_none() ? "" : "settings", {},
      onset ? std::optional<std::string>("onset") : frontend, temperature_c);
  FrontEndContext context = front_end.context;
  if (front_end.array_given && !mics.is_none())
    throw InputError("mics: the settings name frontend.array: give the array once");
  if (!front_end.array_given) {
    if (mics.is_none()) throw InputError("mics: required ('cube', 'cube:SIDE' or 3 × M)");
    context.array = MicsFromPython(mics);
  }
  const MicArray& array = context.array;
  if (audio.ndim() != 2)
    throw InputError("audio: expected an M × N array (one row per microphone), got " +
                     std::to_string(audio.ndim()) + " dimension(s)");
  if (audio.shape(0) != array.size() && audio.shape(1) == array.size())
    throw InputError("audio: " + std::to_string(audio.shape(0)) + " channels, but the array has " +
                     std::to_string(array.size()) +
                     " microphones (rows are microphones: pass audio.T)");
  const bool at_rate = fs == context.sample_rate_hz;
  if (at_rate && (front_end.kind == "srp-phat" || front_end.kind == "gcc-phat")) {
    // Hop by hop from the array itself (a block of it converted at a time, no copy of the whole).
    return HearInBlocks(audio, front_end.kind, context);
  }
  Channels channels;
  if (py::isinstance<py::array_t<float>>(audio))
    channels = ChannelsOf<float>(audio);
  else
    channels = ChannelsOf<double>(py::array_t<double, py::array::forcecast>::ensure(audio));
  py::gil_scoped_release release;
  const RecordedChannels rec =
      PrepareArrayRecording(std::move(channels), fs, array.size(), "audio", context.sample_rate_hz);
  const Observations observed = HearRecording(front_end.kind, context, rec);
  return FromFrames(observed, context.srp.hop / rec.sample_rate_hz, context.srp.max_directions);
}

Scenario ScenarioFromYaml(const py::object& path_or_text) {
  const std::string s = py::str(path_or_text).cast<std::string>();
  if (py::isinstance<py::str>(path_or_text) && s.find('\n') != std::string::npos)
    return ParseScenario(s, "<text>", std::filesystem::current_path());
  if (!std::filesystem::exists(s)) throw InputError(s + ": no such file");
  return LoadScenario(s);
}

PySimulation SimulateFromPython(const Scenario& base, std::optional<std::uint64_t> seed) {
  Scenario scenario = base;
  if (seed) scenario.seed = *seed;
  SimulationResult result;
  {
    py::gil_scoped_release release;
    const Mesh true_mesh = TrueMesh(scenario);
    ValidateScenarioGeometry(scenario, true_mesh);
    result = Simulate(scenario, true_mesh);
  }
  PySimulation out;
  out.observations = FromFrames(result.observed, scenario.frontend_common.hop_s,
                                scenario.frontend_common.max_directions);
  out.poses = PosesToArray(result.poses);
  out.truth.samples = std::move(result.truth);
  out.mics = MicsArray(scenario.signal.array);
  const Channels& audio = result.recording.audio;
  if (!audio.empty()) {
    const std::size_t n = audio.front().size();
    py::array_t<float> a({static_cast<py::ssize_t>(audio.size()), static_cast<py::ssize_t>(n)});
    auto v = a.mutable_unchecked<2>();
    for (std::size_t c = 0; c < audio.size(); ++c)
      for (std::size_t i = 0; i < n; ++i) v(c, i) = static_cast<float>(audio[c][i]);
    out.audio = a;
    out.fs = py::float_(result.recording.sample_rate_hz);
    out.snr_db = result.recording.snr_db;
  }
  return out;
}

}  // namespace

void BindScenario(py::module_& m) {
  BindTables(m);

  py::class_<PySimulation>(m, "Simulation", "What the robot heard in a simulated scenario.")
      .def_readonly("observations", &PySimulation::observations,
                    "The front end's output (Observations, ODAS SSL).")
      .def_readonly("poses", &PySimulation::poses,
                    "The array's poses, N × 8: t, x, y, z, qx, qy, "
                    "qz, qw (TUM's order), every 0.1 s.")
      .def_readonly("truth", &PySimulation::truth, "The true source per hop (Truth).")
      .def_readonly("audio", &PySimulation::audio,
                    "For a front end that hears audio: the array's recording, M × N float32 "
                    "pascals (as audio.wav holds it); None otherwise.")
      .def_readonly("fs", &PySimulation::fs, "The audio's sample rate (Hz), or None.")
      .def_readonly("mics", &PySimulation::mics, "Microphone positions, 3 × M, the array's frame.")
      .def_readonly("snr_db", &PySimulation::snr_db, "The audio's SNR over the active samples.");

  py::class_<Scenario>(m, "Scenario", "A scenario (DESIGN §7): room, source, robot, front end.")
      .def_static(
          "builtin", [](const std::string& name) { return LoadBuiltinScenario(name); },
          py::arg("name"), "A built-in scenario by name (builtin_names() lists them).")
      .def_static("builtin_names", &BuiltinScenarioNames)
      .def_static("from_yaml", &ScenarioFromYaml, py::arg("path_or_text"),
                  "A scenario from a YAML file's path or from YAML text (any text with a "
                  "newline); ValueError 'ORIGIN:LINE: KEY: what is wrong' for bad input.")
      .def_readonly("name", &Scenario::name)
      .def_readonly("description", &Scenario::description)
      .def_readonly("duration_s", &Scenario::duration_s)
      .def_readonly("seed", &Scenario::seed)
      .def_readonly("frontend", &Scenario::frontend)
      .def("hear_through", &HearThrough, py::arg("frontend"),
           "The same scenario heard through another front end (geometric, srp-phat, onset, "
           "gcc-phat), every other key kept: the built-in grid's and the sweep's front-end axis.")
      .def("to_yaml", &ScenarioToYaml, "The scenario with every default filled in.")
      .def("true_mesh", &TrueMesh, "The simulator's mesh of the room.")
      .def(
          "localizer_mesh",
          [](const Scenario& scenario) {
            Mesh mesh = LocalizerMesh(scenario);
            NormalOrientationOptions orientation;
            orientation.interior_point = RobotPoseAt(scenario, 0.0).pose.position;
            OrientNormalsIntoAir(&mesh, orientation);
            return mesh;
          },
          "The localizer's mesh (the reconstruction, unless the scenario says otherwise), "
          "normals oriented from the robot's first position, as `diffloc run` gives it.")
      .def("simulate", &SimulateFromPython, py::arg("seed") = py::none(),
           "Runs the simulator (the GIL released): `diffloc simulate`'s outputs, in memory. "
           "`seed` replaces the scenario's.");

  m.def("doa", &Doa, py::arg("audio"), py::arg("fs"), py::arg("mics") = py::none(),
        py::arg("onset") = false, py::arg("frontend") = py::none(),
        py::arg("settings") = py::none(), py::arg("temperature_c") = 20.0,
        "Directions of arrival from an M × N recording (float32 or float64, any rate from 8 to "
        "384 kHz, resampled to 16 kHz) — the same as `diffloc doa`: SRP-PHAT hops as ODAS "
        "reports them, with onset=True also each onset's arrivals with delay_ms. `mics`: "
        "'cube', 'cube:SIDE' or a 3 × M array in the array frame, channel order. `settings`: the "
        "front end's keys as a scenario's `frontend:` section has them, a dict (e.g. {'srp': "
        "{'min_frequency_hz': 300}}) or YAML text with that section, as `doa --settings`.");
}

}  // namespace diffloc::python
