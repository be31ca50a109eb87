// diffloc's Python module (`import diffloc`): pybind11 bindings over the libraries, with numpy
// shapes as pyroomacoustics' users expect them — microphone positions 3 × M, audio M × N, one row
// per pose, window or hop. Each Bind* registers one part of the module; the converters here are
// shared by them. Every InputError the libraries throw reaches Python as ValueError with the
// message the command line prints.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "core/mesh.h"
#include "core/trajectory.h"

namespace diffloc::python {

namespace py = pybind11;

void BindMesh(py::module_& m);       // Mesh, paths, bands_hz (mesh_bindings.cpp)
void BindScenario(py::module_& m);   // Scenario, Simulation, Observations, Truth, doa
void BindLocalizer(py::module_& m);  // Localizer, Estimates, score, read_tum

// A point from any sequence of three finite numbers; ValueError naming `what` otherwise.
Vec3 ToVec3(const py::handle& value, const std::string& what);

// A float64 array of shape (rows, cols), zero-filled, and a pointer to its data (row-major).
py::array_t<double> NewMatrix(std::size_t rows, std::size_t cols, double** data);

// The array's poses as rows t, x, y, z, qx, qy, qz, qw (TUM's order), and back: a pose array
// (N × 8, times strictly increasing; quaternions normalised, a zero or non-finite one refused) or
// one fixed pose (x, y, z or x, y, z, qx, qy, qz, qw). ValueError naming the row otherwise.
py::array_t<double> PosesToArray(const std::vector<TimedPose>& poses);
Trajectory ToTrajectory(const py::handle& poses);

}  // namespace diffloc::python
