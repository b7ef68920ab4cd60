// braid-sim: run a scene (paper eq. 9 with contact, loads and prescribed motion).
//
// The scene YAML's `scene` key selects what runs:
//   scene: rods        generic rod scenes (wires from polylines or straight/arc/helix,
//                      clamps/drivers, nodal forces/moments, gravity), e.g. the
//                      verification cases in configs/verification/
//   scene: deployment  crimp -> bend -> deploy of a stent into an artery (docs/deployment.md)
//   scene: radial-force  bench test: a free stent in a shrinking and re-expanding rigid
//                      cylinder; radial force, pressure, length vs diameter (docs/bench_tests.md)
//   scene: flexural-rigidity  bench test: the free stent bent by prescribed end rotations;
//                      moment vs curvature (docs/bench_tests.md)
// Output: the simulation HDF5 of docs/formats.md (a bench HDF5 plus CSV for bench
// scenes), written as <out>.part and renamed.  Deployment and bench scenes checkpoint to
// <out>.ckpt; --restart continues from it, --resume continues from it if it was written
// for the same inputs (else moves it to <out>.ckpt.stale and starts from the beginning).
//
//   braid-sim configs/verification/end_moment.yaml -o results/verification/end_moment.h5
//   braid-sim configs/verification/helix_relax.yaml -o /tmp/helix.h5 --threads 2
//   braid-sim SCENE.yaml -o sim.h5 --stent stent.h5 --artery artery.h5 --sdf sdf.h5
//   braid-sim SCENE.yaml -o crimp.h5 --crimp-only ...; braid-sim SCENE.yaml -o sim.h5 --from-crimp crimp.h5 ...
//     (a curvature sweep crimps once: docs/deployment.md "Shared crimp")
//   braid-sim configs/bench/radial_force_quick.yaml -o bench.h5 --stent stent.h5   (+ bench.csv)
#include <chrono>
#include <fstream>
#include <iostream>
#include <sstream>

#include "io/cli.h"
#include "io/config.h"
#include "sim/bench_scene.h"
#include "sim/deploy_scene.h"
#include "sim/progress.h"
#include "sim/rod_scene.h"
#include "sim/sim_writer.h"

namespace {

const char* kExamples =
    "  braid-sim configs/verification/end_moment.yaml -o end_moment.h5\n"
    "  braid-sim configs/verification/helix_relax.yaml -o helix.h5 --threads 2\n"
    "  braid-sim deploy.yaml -o sim.h5 --stent stent.h5 --artery artery.h5 --sdf sdf.h5\n"
    "  braid-sim deploy.yaml -o crimp.h5 --crimp-only ...  then  braid-sim deploy.yaml -o sim.h5 --from-crimp crimp.h5 ...\n"
    "  braid-sim configs/bench/radial_force_quick.yaml -o bench.h5 --stent stent.h5  (also writes bench.csv)\n";

struct Options {
  std::string stent, artery, sdf;
  bool restart = false, resume = false;
  long stop_after = 0;
  bool crimp_only = false;
  std::string from_crimp;
};

std::string file_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// scene: rods
int run_rods(const braid::Config& cfg, const braid::Cli& cli, const Options& opt) {
  using namespace braid;
  if (!opt.stent.empty() || !opt.artery.empty() || !opt.sdf.empty() || opt.restart || opt.resume ||
      opt.stop_after || opt.crimp_only || !opt.from_crimp.empty())
    throw InputError(
        "--stent/--artery/--sdf/--restart/--resume/--stop-after-steps/--crimp-only/--from-crimp do not apply to "
        "'scene: rods'");
  // 1. build the scene (strict config), 2. print the effective parameters
  RodScene scene = read_rod_scene(cfg);
  if (!cli.quiet) std::cout << describe(scene) << std::flush;
  // 3. run, writing frames and history
  const auto t0 = std::chrono::steady_clock::now();
  SimWriter writer(cli.output, scene.model);
  Progress progress(2.0, cli.quiet);
  const RodRunResult r = run_rod_scene(scene, &writer, &progress);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // 4. finish the file and report
  writer.finish({{"wall_time", wall}, {"stable_dt", r.stable_dt}},
                {{"scene", file_text(cfg.file())}, {"scene_kind", "rods"}, {"artery_file", ""},
                 {"sdf_file", ""}, {"stent_file", ""}});
  std::ostringstream os;
  os << "steps " << r.steps << " (rejected " << r.rejected << "), t = " << scene.state.time
     << " s, strain " << r.energy.strain() << " J, kinetic " << r.energy.kinetic << " J, residual "
     << r.force_residual << " N / " << r.moment_residual << " N m";
  progress.done(os.str());
  if (!r.converged)
    throw RuntimeError("relaxation did not reach the residual tolerance (output written to " + cli.output + ")");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  braid::Cli cli("braid-sim", "Run a braidsim scene (rods, deployment, radial-force or flexural-rigidity)",
                 kExamples);
  cli.add_io("scene YAML", "simulation HDF5 to write");
  cli.add_threads();
  Options opt;
  cli.app.add_option("--stent", opt.stent, "stent HDF5 (overrides the scene's)");
  cli.app.add_option("--artery", opt.artery, "artery HDF5 (overrides the scene's)");
  cli.app.add_option("--sdf", opt.sdf, "SDF grid HDF5 (overrides the scene's)");
  auto* restart = cli.app.add_flag("--restart", opt.restart,
                                   "continue from the checkpoint next to the output (<out>.ckpt)");
  cli.app.add_flag("--resume", opt.resume,
                   "continue from <out>.ckpt if it was written for these inputs; else run from the start "
                   "(a checkpoint of other inputs is moved to <out>.ckpt.stale, with a warning)")
      ->excludes(restart);
  cli.app.add_option("--stop-after-steps", opt.stop_after, "fault injection: checkpoint and stop (exit 1) after N steps");
  auto* crimp_only = cli.app.add_flag(
      "--crimp-only", opt.crimp_only,
      "deployment: run the crimp only and write the crimped stent to the output (a crimp file)");
  cli.app.add_option("--from-crimp", opt.from_crimp,
                     "deployment: start from a crimp file of the same scene, stent and catheter")
      ->excludes(crimp_only);
  return cli.run(argc, argv, [&]() -> int {
    if (cli.inputs.size() != 1) throw braid::InputError("expected exactly one scene YAML");
    const braid::Config cfg = braid::Config::load(cli.inputs[0]);
    const std::string kind = cfg.choice("scene", {"rods", "deployment", "radial-force", "flexural-rigidity"});
    if (kind == "rods") return run_rods(cfg, cli, opt);
    braid::RunOptions o;
    o.output = cli.output;
    o.restart = opt.restart;
    o.resume = opt.resume;
    o.quiet = cli.quiet;
    o.stop_after_steps = opt.stop_after;
    o.crimp_only = opt.crimp_only;
    o.from_crimp = opt.from_crimp;
    if (kind != "deployment" && (opt.crimp_only || !opt.from_crimp.empty()))
      throw braid::InputError("--crimp-only/--from-crimp apply to 'scene: deployment' only, not to 'scene: " +
                              kind + "'");
    if (kind == "radial-force" || kind == "flexural-rigidity") {
      // 1. strict config, 2. effective parameters printed by the run, 3. load/unload with
      // checkpoints
      if (!opt.artery.empty() || !opt.sdf.empty())
        throw braid::InputError("--artery/--sdf do not apply to 'scene: " + kind + "'");
      if (kind == "flexural-rigidity") return braid::run_flexural(braid::read_flexural_settings(cfg, opt.stent), o);
      return braid::run_radial_force(braid::read_radial_force_settings(cfg, opt.stent), o);
    }
    // scene: deployment — 1. strict config, 2. effective parameters printed by the run,
    // 3. crimp, bend, deploy, relax with frames/history/checkpoints
    const braid::DeploySettings s = braid::read_deploy_settings(cfg, opt.stent, opt.artery, opt.sdf);
    return braid::run_deployment(s, o);
  });
}
