// `diffloc render KIND (--scenario S [--seed N] | --results DIR) [--out FILE.png] [--size WxH]`:
// one figure of DESIGN §13, drawn offscreen (OSMesa), written as PNG.
#include <cstdio>
#include <memory>

#include "bench/cli/command.h"
#include "bench/eval/figures.h"
#include "core/error.h"

namespace diffloc {
namespace {

struct RenderArgs {
  std::string kind, scenario, results, out, size = "1600x1000";
  std::uint64_t seed = 0;
};

int RunRender(const RenderArgs& args, CommandIo io) {
  FigureRequest r;
  r.kind = args.kind;
  r.scenario = args.scenario;
  r.results = args.results;
  r.seed = args.seed;
  char x = 0, extra = 0;
  if (std::sscanf(args.size.c_str(), "%d%c%d%c", &r.width, &x, &r.height, &extra) != 3 || x != 'x')
    throw InputError("--size " + args.size + ": expected WIDTHxHEIGHT, e.g. 1600x1000");
  if (r.width < 200 || r.height < 150 || r.width > 8192 || r.height > 8192)
    throw InputError("--size " + args.size + ": each side must be in [200, 8192] x [150, 8192]");
  const std::string out = args.out.empty() ? args.kind + ".png" : args.out;
  const render::Image image = RenderFigure(r);
  render::WritePng(image, out);
  io.err << "wrote " << out << " (" << image.width() << "x" << image.height() << ")\n";
  return 0;
}

}  // namespace

void RegisterRenderCommand(CLI::App& app, CommandIo io, CommandAction* action) {
  auto args = std::make_shared<RenderArgs>();
  std::string kinds;
  for (const std::string& k : FigureKinds()) kinds += (kinds.empty() ? "" : " | ") + k;
  CLI::App* sub = app.add_subcommand("render", "Draw a figure offscreen as PNG (DESIGN 13)");
  sub->add_option("kind", args->kind, kinds)->required();
  sub->add_option("--scenario", args->scenario,
                  "Built-in name or YAML (scene-*, error-time, onsets)");
  sub->add_option("--seed", args->seed, "Seed (default: the scenario's)");
  sub->add_option("--results", args->results, "A `diffloc bench` folder (nd-sweep, suite)");
  sub->add_option("--out", args->out, "PNG file (default KIND.png)");
  sub->add_option("--size", args->size, "WIDTHxHEIGHT")->capture_default_str();
  sub->callback([=] { *action = [=] { return RunRender(*args, io); }; });
}

}  // namespace diffloc
