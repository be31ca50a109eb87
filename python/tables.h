// diffloc's Python module: what a run produces, each kept in its C++ form and shown to Python as
// columns (numpy arrays by name) and as the text of the file the command line writes, so that a
// round trip through Python and one through the CLI's files give the same bytes.
#pragma once

#include <string>
#include <vector>

#include "core/localizer.h"
#include "python/bindings.h"
#include "scenarios/simulation.h"

namespace diffloc::python {

// Directions of arrival as ODAS SSL JSON text (one object per hop, onsets' objects between them),
// with the hop length its timeStamp counts. The text is the form the localizer reads, as from a
// robot: Localizer.run parses it with its parameter file's thresholds.
struct PyObservations {
  std::string text;
  double hop_s = 0.008;
};

struct PyTruth {
  std::vector<TruthSample> samples;  // truth.csv's rows
};

struct PyEstimates {
  std::vector<WindowEstimate> windows;  // estimates.csv's rows
};

// Observations, Truth and Estimates (tables.cpp).
void BindTables(py::module_& m);

}  // namespace diffloc::python
