// stt-design SCENARIO --out DESIGN.yaml [--evaluations N] [--seed S] [--max-speed V]: searches
// the tube and controller keys for the shortest reach time that the sound feasibility
// certificate accepts, at the scenario's tau_max, plant bounds, task and obstacles, and writes
// the scenario with the tuned keys replaced (docs/DESIGN.md). Every candidate is re-checked by the
// certificate and by the in-process closed loop at the scenario's dt; nothing that fails is
// written. Exit codes: 0 written, 1 refused (no candidate passed; the failing condition on
// stderr), 2 malformed scenario or options, 4 the output could not be written.
#include <CLI/CLI.hpp>

#include "design_tool.hpp"
#include "stt/cli_options.hpp"

int main(int argc, char** argv) {
  using stt::cli::AddChecked;
  CLI::App app{
      "Searches the tube and controller keys for the fastest design the sound feasibility "
      "certificate accepts (NLopt: LN_COBYLA for the widest certified tube, then GN_ISRES and "
      "LN_COBYLA for the earliest arrival) and writes it as a scenario (docs/DESIGN.md)"};
  app.footer(
      "Exit codes:\n  0  design written (certified, and the closed loop met the task)\n"
      "  1  refused: no candidate passed the certificate and the closed loop (nothing written)\n"
      "  2  malformed scenario or options (nothing written)\n"
      "  4  the output file could not be written");
  stt::design::ToolOptions tool;
  stt::design::SearchOptions& options = tool.search;
  app.add_option("scenario", tool.path, "scenario YAML file (method input_constrained)")
      ->required();
  app.add_option("--out", tool.out_path, "the designed scenario (YAML) to write")->required();
  AddChecked(app, "--evaluations", options.evaluations,
             "tube runs (objective evaluations) of the global and the local phase",
             CLI::Range(2, 1000000));
  AddChecked(app, "--certificate-evaluations", options.certificate_evaluations,
             "budget of the first phase (the widest certified tube; no tube runs)",
             CLI::Range(1, 1000000));
  app.add_option("--seed", options.seed, "random seed of the global phase")->capture_default_str();
  app.add_option("--max-speed", options.limits.max_speed,
                 "extra constraint v_max + ||p_v|| <= V (units/s): the speed the scenario's "
                 "bounds.vm_max was derived for (default: none)")
      ->check(CLI::PositiveNumber);
  app.add_option("--search-dt", options.search_dt,
                 "dt (s) of the tube runs during the search (default: 10 sim.dt, at most 0.01, "
                 "never finer than sim.dt); the result is always verified at sim.dt")
      ->check(CLI::Range(1e-6, 0.1));
  AddChecked(app, "--global-fraction", options.global_fraction,
             "share of the evaluations for the global phase (GN_ISRES); 0: local only",
             CLI::Range(0.0, 0.95));
  AddChecked(app, "--global-algorithm", options.global_algorithm,
             "isres (GN_ISRES, seeded) or direct (GN_ORIG_DIRECT_L, deterministic)",
             CLI::IsMember({"isres", "direct"}));
  AddChecked(app, "--spread", options.spread,
             "the search box reaches this factor either side of the input's values "
             "(psi_a: its square root)",
             CLI::Range(1.01, 1e6));
  AddChecked(app, "--verify", tool.verify,
             "how many of the best certified candidates to try in the closed loop, best "
             "first, until one meets the task",
             CLI::Range(1, 1000));
  app.add_option("--name", tool.name, "the designed scenario's name (default: the input's)");
  app.add_flag("--quiet", tool.quiet, "no progress line");
  app.add_option("--log", tool.log_path, "write every evaluation of the search to this CSV file");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? stt::design::kWritten : stt::design::kBadInput;
  }

  return stt::design::RunDesignTool(tool);
}
