#include "python/tables.h"

#include <pybind11/stl.h>

#include <cmath>
#include <functional>
#include <limits>
#include <map>

#include "core/error.h"
#include "core/odas_reader.h"

namespace diffloc::python {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A column of `rows` as a 1-d numpy array of T.
template <typename T, typename Row, typename Get>
py::array_t<T> Column(const std::vector<Row>& rows, Get get) {
  py::array_t<T> out(static_cast<py::ssize_t>(rows.size()));
  auto v = out.template mutable_unchecked<1>();
  for (std::size_t i = 0; i < rows.size(); ++i) v(static_cast<py::ssize_t>(i)) = get(rows[i]);
  return out;
}

// Every direction of the text, one row each, weak ones included (E ≥ 0).
struct DirectionRow {
  long long object, time_stamp;
  double t;
  ArrayDirection d;
};

std::vector<DirectionRow> DirectionRows(const PyObservations& o) {
  OdasReadOptions options;
  options.hop_s = o.hop_s;
  options.energy_threshold = 0;
  std::vector<DirectionRow> rows;
  const std::vector<OdasHop> hops = ParseOdasSsl(o.text, "observations", options);
  for (std::size_t h = 0; h < hops.size(); ++h)
    for (const ArrayDirection& d : hops[h].directions)
      rows.push_back({static_cast<long long>(h), hops[h].time_stamp, hops[h].time_s, d});
  return rows;
}

py::dict ObservationColumns(const PyObservations& o) {
  const std::vector<DirectionRow> rows = DirectionRows(o);
  py::dict c;
  c["object"] = Column<long long>(rows, [](const DirectionRow& r) { return r.object; });
  c["time_stamp"] = Column<long long>(rows, [](const DirectionRow& r) { return r.time_stamp; });
  c["t"] = Column<double>(rows, [](const DirectionRow& r) { return r.t; });
  c["x"] = Column<double>(rows, [](const DirectionRow& r) { return r.d.direction.x(); });
  c["y"] = Column<double>(rows, [](const DirectionRow& r) { return r.d.direction.y(); });
  c["z"] = Column<double>(rows, [](const DirectionRow& r) { return r.d.direction.z(); });
  c["E"] = Column<double>(rows, [](const DirectionRow& r) { return r.d.energy; });
  c["delay_ms"] =
      Column<double>(rows, [](const DirectionRow& r) { return r.d.delay_ms.value_or(kNaN); });
  c["spread_deg"] =
      Column<double>(rows, [](const DirectionRow& r) { return r.d.spread_deg.value_or(kNaN); });
  return c;
}

PyTruth TruthFromColumns(const py::handle& t_in, const py::handle& source_in,
                         const py::handle& active_in, const py::handle& los_in) {
  using Doubles = py::array_t<double, py::array::c_style | py::array::forcecast>;
  using Flags = py::array_t<bool, py::array::c_style | py::array::forcecast>;
  const Doubles t = Doubles::ensure(t_in), source = Doubles::ensure(source_in);
  const Flags active = Flags::ensure(active_in);
  const Flags los = los_in.is_none() ? Flags() : Flags::ensure(los_in);
  if (!t || t.ndim() != 1 || t.shape(0) == 0) throw InputError("t: expected N ≥ 1 times (s)");
  const py::ssize_t n = t.shape(0);
  if (!source || source.ndim() != 2 || source.shape(0) != n || source.shape(1) != 3)
    throw InputError("source: expected N × 3 positions (m), one per time");
  if (!active || active.ndim() != 1 || active.shape(0) != n)
    throw InputError("active: expected N flags, one per time");
  if (!los_in.is_none() && (!los || los.ndim() != 1 || los.shape(0) != n))
    throw InputError("los: expected N flags, one per time");
  PyTruth truth;
  for (py::ssize_t i = 0; i < n; ++i) {
    TruthSample s;
    s.t = t.at(i);
    s.source = Vec3(source.at(i, 0), source.at(i, 1), source.at(i, 2));
    if (!std::isfinite(s.t) || !s.source.allFinite())
      throw InputError("row " + std::to_string(i) + ": times and positions must be finite");
    if (i > 0 && !(s.t > truth.samples.back().t))
      throw InputError("t: row " + std::to_string(i) + ": times must increase");
    s.active = active.at(i);
    s.los = !los_in.is_none() && los.at(i);
    truth.samples.push_back(s);
  }
  return truth;
}

py::dict TruthColumns(const PyTruth& truth) {
  const std::vector<TruthSample>& s = truth.samples;
  py::dict c;
  c["t"] = Column<double>(s, [](const TruthSample& r) { return r.t; });
  c["x"] = Column<double>(s, [](const TruthSample& r) { return r.source.x(); });
  c["y"] = Column<double>(s, [](const TruthSample& r) { return r.source.y(); });
  c["z"] = Column<double>(s, [](const TruthSample& r) { return r.source.z(); });
  c["active"] = Column<bool>(s, [](const TruthSample& r) { return r.active; });
  c["los"] = Column<bool>(s, [](const TruthSample& r) { return r.los; });
  c["source"] = Column<int>(s, [](const TruthSample& r) { return r.source_id; });
  return c;
}

py::dict EstimateColumns(const PyEstimates& estimates) {
  using E = WindowEstimate;
  const std::vector<E>& w = estimates.windows;
  const auto coordinate = [&w](int i) {
    return Column<double>(w, [i](const E& e) { return e.converged ? e.position[i] : kNaN; });
  };
  py::dict c;
  c["t"] = Column<double>(w, [](const E& e) { return e.t; });
  c["x"] = coordinate(0);
  c["y"] = coordinate(1);
  c["z"] = coordinate(2);
  c["converged"] = Column<bool>(w, [](const E& e) { return e.converged; });
  c["has_observations"] = Column<bool>(w, [](const E& e) { return e.has_observations; });
  c["gv"] = Column<double>(w, [](const E& e) { return e.gv; });
  c["axis_m"] = Column<double>(w, [](const E& e) { return e.axis_m; });
  c["ess"] = Column<double>(w, [](const E& e) { return e.ess; });
  c["n_direct"] = Column<int>(w, [](const E& e) { return e.counts.direct; });
  c["n_reflection"] = Column<int>(w, [](const E& e) { return e.counts.reflection; });
  c["n_diffraction"] = Column<int>(w, [](const E& e) { return e.counts.diffraction; });
  c["trace_ms"] = Column<double>(w, [](const E& e) { return e.trace_ms; });
  c["filter_ms"] = Column<double>(w, [](const E& e) { return e.filter_ms; });
  c["rays_cut"] = Column<int>(w, [](const E& e) { return e.counts.cut; });
  c["source"] = Column<int>(w, [](const E& e) { return e.source_id; });
  return c;
}

// The Python face every table shares: columns(), [name], keys(), len().
template <typename T>
void AddColumns(py::class_<T>& cls, py::dict (*columns)(const T&), std::size_t (*rows)(const T&)) {
  cls.def("columns", columns, "Every column as a numpy array, by name.")
      .def("keys", [columns](const T& t) { return columns(t).attr("keys")(); })
      .def("__getitem__",
           [columns](const T& t, const std::string& name) {
             py::dict c = columns(t);
             if (!c.contains(name)) {
               std::string names;
               for (const auto& item : c)
                 names += (names.empty() ? "" : ", ") + py::str(item.first).cast<std::string>();
               throw py::key_error("'" + name + "' is not a column (" + names + ")");
             }
             return c[py::str(name)];
           })
      .def("__len__", rows);
}

}  // namespace

void BindTables(py::module_& m) {
  py::class_<PyObservations> observations(
      m, "Observations",
      "Directions of arrival in the array's frame, as ODAS SSL JSON (one object per hop; an "
      "onset's arrivals, with delay_ms, in objects of their own).");
  observations
      .def_static(
          "from_odas_json",
          [](const std::string& text, double hop_s) {
            PyObservations o{text, hop_s};
            OdasReadOptions options;
            options.hop_s = hop_s;
            std::string why;
            if (!options.IsValid(&why)) throw InputError("hop_s: " + why);
            ParseOdasSsl(text, "observations", options);  // refuses what localize would refuse
            return o;
          },
          py::arg("text"), py::arg("hop_s") = OdasReadOptions{}.hop_s,
          "Observations from ODAS SSL JSON text (ODAS's own output or `diffloc doa`'s); "
          "ValueError 'observations:LINE: …' for what `diffloc localize` refuses.")
      .def(
          "to_odas_json", [](const PyObservations& o) { return o.text; },
          "The ODAS SSL JSON text, byte for byte what the command line writes.")
      .def_readonly("hop_s", &PyObservations::hop_s);
  AddColumns<PyObservations>(observations, &ObservationColumns,
                             [](const PyObservations& o) { return DirectionRows(o).size(); });

  py::class_<PyTruth> truth(m, "Truth", "The true source per hop (truth.csv).");
  truth
      .def(py::init(&TruthFromColumns), py::arg("t"), py::arg("source"), py::arg("active"),
           py::arg("los") = py::none(),
           "From columns: times t (N, increasing), source positions (N × 3), whether it "
           "sounded (N) and whether it was in line of sight (N; all False when None).")
      .def_static(
          "from_csv", [](const std::string& path) { return PyTruth{ReadTruthCsv(path)}; },
          py::arg("path"))
      .def("to_csv", [](const PyTruth& t) { return TruthToCsv(t.samples); });
  AddColumns<PyTruth>(truth, &TruthColumns, [](const PyTruth& t) { return t.samples.size(); });

  py::class_<PyEstimates> estimates(m, "Estimates",
                                    "The localizer's estimate per window "
                                    "(estimates.csv; x, y, z NaN without one).");
  estimates
      .def_static(
          "from_csv", [](const std::string& path) { return PyEstimates{ReadEstimatesCsv(path)}; },
          py::arg("path"), "Reads estimates.csv (t, x, y, z and converged are read back).")
      .def("to_csv", [](const PyEstimates& e) { return EstimatesToCsv(e.windows); });
  AddColumns<PyEstimates>(estimates, &EstimateColumns,
                          [](const PyEstimates& e) { return e.windows.size(); });
}

}  // namespace diffloc::python
