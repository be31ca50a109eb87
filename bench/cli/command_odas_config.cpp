// `diffloc odas-config (--array cube[:SIDE] | --mics mics.yaml) [--out odas.cfg]`: an ODAS
// (odaslive) configuration for the same array as `doa` uses — microphone positions, 16 kHz, hop
// 128, frame 512, SSL with 4 potential sources written as JSON to a file — so that a robot's
// real ODAS output can be fed to `diffloc localize` (DESIGN §5.3).
#include <cstdio>
#include <memory>
#include <sstream>

#include "bench/cli/array_spec.h"
#include "bench/cli/command.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/string_format.h"

namespace diffloc {
namespace {

struct OdasConfigArgs {
  std::string array, mics, out;
  std::string input = "audio.raw";  // 16-bit little-endian interleaved samples
  std::string ssl = "ssl.json";
  std::string ssl_socket;  // HOST:PORT: odaslive connects there (diffloc live --odas tcp://…)
};

// The SSL sink's interface: a file, or a socket odaslive connects to.
std::string SslInterface(const OdasConfigArgs& args) {
  if (args.ssl_socket.empty()) return "type = \"file\"; path = \"" + args.ssl + "\";";
  const std::size_t colon = args.ssl_socket.rfind(':');
  const std::string host = colon == std::string::npos ? "" : args.ssl_socket.substr(0, colon);
  const std::string port = colon == std::string::npos ? "" : args.ssl_socket.substr(colon + 1);
  const bool digits = !port.empty() && port.size() <= 5 &&
                      port.find_first_not_of("0123456789") == std::string::npos;
  if (host.empty() || !digits || std::stoi(port) < 1 || std::stoi(port) > 65535)
    throw InputError("--ssl-socket " + args.ssl_socket +
                     ": expected HOST:PORT with a port in 1..65535");
  return "type = \"socket\"; ip = \"" + host + "\"; port = " + port + ";";
}

std::string Triple(double a, double b, double c) {
  std::string s = StringPrintf("( %+.4f, %+.4f, %+.4f )", a, b, c);
  return s;
}

// The configuration text (libconfig syntax, as odaslive reads it).
std::string OdasConfig(const MicArray& array, const OdasConfigArgs& args) {
  const int n = array.size();
  std::ostringstream c;
  c << "# ODAS (odaslive) configuration written by `diffloc odas-config` for a " << n
    << "-microphone array.\n# Run: odaslive -c THIS_FILE; feed " << args.ssl
    << " to `diffloc localize --observations`.\nversion = \"2.1\";\n\n"
    << "raw: {\n  fS = 16000;\n  hopSize = 128;\n  nBits = 16;\n  nChannels = " << n
    << ";\n  interface: { type = \"file\"; path = \"" << args.input << "\"; };\n};\n\n"
    << "mapping: { map: (";
  for (int m = 0; m < n; ++m) c << (m ? ", " : "") << m + 1;
  c << "); };\n\n"
    << "general: {\n  epsilon = 1E-20;\n  size: { hopSize = 128; frameSize = 512; };\n"
    << "  samplerate: { mu = 16000; sigma2 = 0.0; };\n"
    << "  speedofsound: { mu = 343.0; sigma2 = 25.0; };\n  mics = (\n";
  for (int m = 0; m < n; ++m) {
    const Vec3& p = array.positions[m];
    // Omnidirectional: every direction passes (angle 180°).
    c << "    { mu = " << Triple(p.x(), p.y(), p.z())
      << "; sigma2 = ( +0.0, +0.0, +0.0, +0.0, +0.0, +0.0, +0.0, +0.0, +0.0 );"
      << " direction = ( +0.0, +0.0, +1.0 ); angle = ( 180.0, 180.0 ); }" << (m + 1 < n ? "," : "")
      << "\n";
  }
  c << "  );\n  spatialfilters = ( { direction = ( +0.0, +0.0, +1.0 ); angle = ( 180.0, 180.0 ); } "
       ");\n"
    << "  nThetas = 181;\n  gainMin = 0.25;\n};\n\n"
    << "sne: { b = 3; alphaS = 0.1; L = 150; delta = 3.0; alphaD = 0.1; };\n\n"
    << "ssl: {\n  nPots = 4;\n  nMatches = 10;\n  probMin = 0.5;\n  nRefinedLevels = 1;\n"
    << "  interpRate = 4;\n  scans = ( { level = 2; delta = -1; }, { level = 4; delta = -1; } );\n"
    << "  potential: { format = \"json\"; interface: { " << SslInterface(args) << " }; };\n};\n\n"
    << "sst: {\n  mode = \"kalman\";\n  add = \"dynamic\";\n"
    << "  active = ( { weight = 1.0; mu = 0.3; sigma2 = 0.0025 } );\n"
    << "  inactive = ( { weight = 1.0; mu = 0.15; sigma2 = 0.0025 } );\n"
    << "  sigmaR2_prob = 0.0025;\n  sigmaR2_active = 0.0225;\n  sigmaR2_target = 0.0025;\n"
    << "  Pfalse = 0.1;\n  Pnew = 0.1;\n  Ptrack = 0.8;\n  theta_new = 0.9;\n  N_prob = 5;\n"
    << "  theta_prob = 0.8;\n  N_inactive = ( 150, 200, 250, 250 );\n  theta_inactive = 0.9;\n"
    << "  kalman: { sigmaQ = 0.001; };\n"
    << "  particle: { nParticles = 1000; st_alpha = 2.0; st_beta = 0.04; st_ratio = 0.5;"
    << " ve_alpha = 0.05; ve_beta = 0.2; ve_ratio = 0.3; ac_alpha = 0.5; ac_beta = 0.2;"
    << " ac_ratio = 0.2; Nmin = 0.7; };\n  target: ();\n"
    << "  tracked: { format = \"undefined\"; interface: { type = \"blackhole\"; }; };\n};\n\n"
    << "sss: {\n  mode_sep = \"dds\";\n  mode_pf = \"ss\";\n  gain_sep = 1.0;\n  gain_pf = 10.0;\n"
    << "  dds: {};\n  dgss: { mu = 0.01; lambda = 0.5; };\n  dmvdr: {};\n"
    << "  ms: { alphaPmin = 0.07; eta = 0.5; alphaZ = 0.8; thetaWin = 0.3; alphaWin = 0.3;"
    << " maxAbsenceProb = 0.9; Gmin = 0.01; winSizeLocal = 3; winSizeGlobal = 23;"
    << " winSizeFrame = 256; };\n  ss: { Gmin = 0.01; Gmid = 0.9; Gslope = 10.0; };\n"
    << "  separated: { fS = 16000; hopSize = 128; nBits = 16; interface: { type = \"blackhole\"; "
       "}; };\n"
    << "  postfiltered: { fS = 16000; hopSize = 128; nBits = 16; gain = 10.0;"
    << " interface: { type = \"blackhole\"; }; };\n};\n\n"
    << "classify: {\n  frameSize = 1024;\n  winSize = 3;\n  tauMin = 32;\n  tauMax = 200;\n"
    << "  deltaTauMax = 7;\n  alpha = 0.3;\n  gamma = 0.05;\n  phiMin = 0.15;\n  r0 = 0.2;\n"
    << "  category: { format = \"undefined\"; interface: { type = \"blackhole\"; }; };\n};\n";
  return c.str();
}

int RunOdasConfig(const OdasConfigArgs& args, CommandIo io) {
  const MicArray array = ArrayFromCommandLine(args.array, args.mics);
  const std::string text = OdasConfig(array, args);
  if (WriteOutput(io, args.out, text))
    io.err << "wrote " << args.out << " (" << array.size() << " microphones)\n";
  return 0;
}

}  // namespace

void AddOdasConfigCommand(CLI::App* sub, CommandIo io, CommandAction* action) {
  const auto args = BindCommand<OdasConfigArgs>(sub, io, action, RunOdasConfig);
  sub->add_option("--array", args->array, "cube or cube:SIDE (metres)");
  sub->add_option("--mics", args->mics, "YAML: microphones: [[x, y, z], ...] in channel order");
  sub->add_option("--input", args->input, "The raw 16-bit interleaved input odaslive reads")
      ->capture_default_str();
  sub->add_option("--ssl", args->ssl, "Where odaslive writes the SSL JSON")->capture_default_str();
  sub->add_option("--ssl-socket", args->ssl_socket,
                  "HOST:PORT: odaslive sends the SSL JSON to this socket instead (diffloc live "
                  "--odas tcp://HOST:PORT listens there)")
      ->excludes(sub->get_option("--ssl"));
  sub->add_option("--out", args->out, "Write here (default: standard output)");
}

}  // namespace diffloc
