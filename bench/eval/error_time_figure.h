// diffloc: the error-time figure (DESIGN §13) — each run's L2 error per window against time —
// of a scenario's run or of a user's own estimates and truth; `RenderFigure` dispatches to it.
#pragma once

#include "bench/eval/figures.h"
#include "render/image.h"

namespace diffloc {

// One seed of r.scenario (its own unless r.seed) through both presets' RA-SSL and DA-SSL.
render::Image ErrorTimeFigure(const FigureRequest& r);

// r.own's estimates against its truth (both required: InputError naming --estimates and
// --truth otherwise).
render::Image OwnErrorTimeFigure(const FigureRequest& r);

}  // namespace diffloc
