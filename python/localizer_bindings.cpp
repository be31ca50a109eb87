// diffloc's Python module: the localizer, scoring and the robot's trajectory files.
#include <pybind11/stl.h>

#include <memory>

#include "bench/eval/scoring.h"
#include "core/error.h"
#include "core/localizer.h"
#include "core/string_format.h"
#include "python/bindings.h"
#include "python/tables.h"
#include "scenarios/localizer_params.h"

namespace diffloc::python {
namespace {

// A keyword argument as the YAML scalar of a parameter file.
std::string YamlScalar(const std::string& key, const py::handle& value) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::int_>(value)) return py::str(value).cast<std::string>();
  if (py::isinstance<py::float_>(value)) return ShortestNumber(value.cast<double>());
  if (py::isinstance<py::str>(value))
    return py::module_::import("json").attr("dumps")(value).cast<std::string>();
  throw InputError(key + ": expected a number, a flag or a name, not " +
                   py::str(py::type::of(value).attr("__name__")).cast<std::string>());
}

// The localizer with its parameters resolved as `diffloc localize --preset P --params F` would:
// the preset first, then each keyword (a key of the parameter file, `diffloc keys` lists them).
class PyLocalizer {
 public:
  PyLocalizer(const Mesh& mesh, const std::string& preset, const py::kwargs& params) : mesh_(mesh) {
    std::string yaml;
    for (const auto& item : params) {
      const std::string key = py::str(item.first).cast<std::string>();
      yaml += key + ": " + YamlScalar(key, item.second) + "\n";
    }
    ParseLocalizerParams(yaml.empty() ? "{}" : yaml, "Localizer(**params)", &options_, &odas_,
                         PresetFromName(preset, "preset"));
  }

  PyEstimates Run(const PyObservations& observations, const py::handle& poses_in) const {
    const Trajectory poses = ToTrajectory(poses_in);
    OdasReadOptions odas = odas_;
    odas.hop_s = observations.hop_s;
    py::gil_scoped_release release;
    const std::vector<OdasHop> hops = ParseOdasSsl(observations.text, "observations", odas);
    Localizer localizer(mesh_, options_);
    return PyEstimates{localizer.Run(hops, poses)};
  }

  std::string ParamsYaml() const { return LocalizerParamsToYaml(options_, odas_); }
  double window_s() const { return options_.window_s; }

 private:
  Mesh mesh_;
  LocalizerOptions options_;
  OdasReadOptions odas_;
};

py::dict ScoreDict(const Score& s) {
  py::dict d;
  d["windows"] = s.windows;
  d["active_windows"] = s.active_windows;
  d["estimated_windows"] = s.estimated_windows;
  d["nlos_windows"] = s.nlos_windows;
  d["nlos_estimated"] = s.nlos_estimated;
  d["mean_l2_m"] = s.mean_l2_m;
  d["mean_l2_nlos_m"] = s.mean_l2_nlos_m;
  d["fraction_estimated"] = s.fraction_estimated;
  d["cutoff_m"] = s.cutoff_m;
  d["cutoff_error_m"] = s.cutoff_error_m;
  py::list per;
  for (const Score::PerSource& p : s.per_source) {
    py::dict one;
    one["active_windows"] = p.active_windows;
    one["assigned_windows"] = p.assigned_windows;
    one["cutoff_error_m"] = p.cutoff_error_m;
    per.append(one);
  }
  d["per_source"] = per;
  return d;
}

}  // namespace

void BindLocalizer(py::module_& m) {
  py::class_<PyLocalizer>(m, "Localizer",
                          "The diffraction-aware localizer (backward rays + particle filter, "
                          "DESIGN §5) on the robot's mesh.")
      .def(py::init<const Mesh&, const std::string&, const py::kwargs&>(), py::arg("mesh"),
           py::arg("preset") = "diffloc",
           "preset: 'diffloc' (the default) or 'paper' (as published); every other keyword is a "
           "key of the parameter file (`diffloc keys` lists them), e.g. N_d=0 for RA-SSL, "
           "seed=3, likelihood='hybrid'. ValueError names a bad key or value.")
      .def("run", &PyLocalizer::Run, py::arg("observations"), py::arg("poses"),
           "Every window from 0 to the last hop (the GIL released): the estimates of `diffloc "
           "localize` for the same observations, poses and parameters. `poses`: N × 8 (t, x, y, "
           "z, qx, qy, qz, qw) or one fixed pose.")
      .def("params_yaml", &PyLocalizer::ParamsYaml,
           "Every parameter at its value, as a parameter file (`diffloc localize --params`).")
      .def_property_readonly("window_s", &PyLocalizer::window_s);

  m.def(
      "score",
      [](const PyEstimates& estimates, const PyTruth& truth, double cutoff_m, double window_s) {
        CheckCutoff(cutoff_m, "cutoff_m");
        if (!(window_s > 0)) throw InputError("window_s: must be > 0");
        if (truth.samples.empty()) throw InputError("truth: no samples");
        return ScoreDict(ScoreEstimates(estimates.windows, truth.samples, window_s, cutoff_m));
      },
      py::arg("estimates"), py::arg("truth"), py::arg("cutoff_m") = kDefaultCutoffM,
      py::arg("window_s") = LocalizerOptions{}.window_s,
      "The scores of `diffloc score` (DESIGN §8): cutoff_error_m (a window with sound but no "
      "estimate counts cutoff_m), mean_l2_m over the estimated windows, and the counts. With "
      "several true sources cutoff_error_m is the windows' OSPA (order 1, cutoff_m), and "
      "per_source holds each source's cutoff_error_m after the windows' optimal assignment "
      "with its active and assigned windows (one entry for a lone source).");

  m.def(
      "read_tum",
      [](const std::string& path) { return PosesToArray(ReadTumTrajectory(path).poses()); },
      py::arg("path"),
      "A TUM trajectory file (poses.txt) as N × 8 rows t, x, y, z, qx, qy, qz, qw.");
}

}  // namespace diffloc::python
