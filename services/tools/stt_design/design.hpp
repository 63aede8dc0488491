// stt-design's library: the search for the fastest design that the sound feasibility
// certificate accepts (docs/DESIGN.md). The search space is ten scenario keys (the tube's gains,
// epsilon and nu; the controller's v_max, mu_v, p_v, q_v and psi_a); the plant bounds, the task,
// the obstacles and tau_max are never touched. The objective is the tube's own reach time, which
// does not depend on the plant (the tube sees only the obstacle measurements), computed by the
// same tracker and tube stages as the closed loop; the certificate's conditions are the
// constraints. Every candidate is re-checked by the certificate and by the closed loop at the
// scenario's dt before it may be written.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "stt/feasibility.hpp"
#include "stt/run.hpp"
#include "stt/scenario.hpp"

namespace stt::design {

// The values of the tuned keys.
struct Tuning {
  double k1 = 0.0;       // tube.k1 (units/s)
  double k2 = 0.0;       // tube.k2 (units/s)
  double k3 = 0.0;       // tube.k3 (units/s)
  double epsilon = 0.0;  // tube.epsilon (units^(1/3))
  double nu = 0.0;       // tube.nu (1/units)
  double v_max = 0.0;    // controller.v_max (units/s)
  double mu_v = 0.0;     // controller.mu_v (1/s)
  Vec p_v;               // controller.p_v (units/s)
  Vec q_v;               // controller.q_v (units/s)
  double psi_a = 0.0;    // controller.psi_a
};

Tuning TuningOf(const Scenario& scenario);
// The scenario with the tuned keys replaced (everything else as it was).
Scenario WithTuning(Scenario scenario, const Tuning& tuning);

// One coordinate of the search vector: the natural logarithm of a tuned key's value (p_v and q_v:
// of a factor on the input's vector, so the input's per-axis proportions are kept). The box is
// [input / spread, input * spread] intersected with the key's range in the parameter table.
struct SearchCoordinate {
  std::string key;     // the scenario key, e.g. "tube.k1" ("controller.p_v": the factor)
  double lower = 0.0;  // ln of the smallest value (or factor)
  double upper = 0.0;  // ln of the largest
  double start = 0.0;  // ln of the input's value (factor 1 for p_v, q_v), clamped into the box
};

struct SearchSpace {
  Tuning input;                               // the input scenario's values
  std::vector<SearchCoordinate> coordinates;  // the ten coordinates, in Tuning's order
  // The tuning a search vector stands for.
  Tuning TuningAt(const std::vector<double>& x) const;
  std::vector<double> Start() const;
};

// spread: how far the box reaches either side of the input's value (a factor > 1); psi_a gets the
// square root of it (Psi's constants change fast with a).
SearchSpace MakeSearchSpace(const Scenario& input, double spread = 100.0);

// The tube alone, as the closed loop computes it: the true obstacles measured (with the
// scenario's noise and seed), tracked, and fed to the tube law, Euler-stepped by dt. The tube
// never sees the plant, so this is the closed loop's tube exactly when dt is the scenario's.
// It runs until the tube lies inside T or until cap_s.
struct TubeRun {
  bool reached = false;      // the tube lay inside T (TubeSample::reached) before the cap
  double reach_time = -1.0;  // s, first sample with reached; -1 when not reached
  // The run's reach time is when the STATE last entered T; the state follows the centre inside
  // the tube, so the centre's last entry estimates it (and the tube may settle next to an unsafe
  // set near T without ever lying inside T, as the shipped spacecraft's does, while the state is
  // in T: the tube's own reach time would miss that).
  bool center_in_target = false;    // ||c - eta|| <= radius of T at the end
  double center_entry_time = -1.0;  // s, the centre's last entry into T; -1 when outside
  double distance_left = 0.0;       // ||c - eta|| at the end (units)
  std::int64_t steps = 0;
};
TubeRun RunTube(const Scenario& scenario, double dt_s, double cap_s);
// A condition this close to its edge (margin / size) is "active" at an optimum.
inline constexpr double kActiveMargin = 1e-3;

// The certificate's verdict on one design, as the optimizer sees it.
struct CertificateFigures {
  bool feasible = false;  // CheckScenarioFeasibility(...).feasible(), the sound certificate
  // The condition with the smallest margin relative to its size (the binding one), and that margin
  // (margin / max(|required|, |available|); < 0 when it fails).
  std::string binding;
  double binding_margin = 0.0;
  // Every condition within kActiveMargin of its edge (relative margin), smallest first.
  std::vector<std::string> active;
  std::string failure;  // FeasibilityReport::failure_message(), "" when feasible
  FeasibilityReport report;
};
CertificateFigures Certify(const Scenario& scenario);

// Design limits beyond the certificate, which is a continuous-time statement about the plant
// bounds; each is a row like a certificate condition (holds when available >= required):
//  - max_speed (when max_speed > 0): the largest speed the certificate lets the state reach,
//    v_max + ||p_v|| (docs/CERTIFICATE.md, Lemma 3 step 3), within the speed the designer's
//    bounds.vm_max was derived for;
// The sampled-data funnel at sim.dt is no longer a design limit: it is the certificate's own
// sampled_funnel[i] rows (CheckFeasibility, TimeModel::kSampled; docs/CERTIFICATE.md).
struct DesignLimits {
  double max_speed = 0.0;  // units/s; <= 0: none
};
double CertifiedSpeed(const Tuning& tuning);  // v_max + ||p_v|| (units/s)
std::vector<FeasibilityCondition> CheckLimits(const Scenario& scenario,
                                              const FeasibilityReport& report,
                                              const DesignLimits& limits);

struct Candidate {
  std::vector<double> x;  // the search vector (SearchSpace::TuningAt(x) == tuning)
  Tuning tuning;
  // s, TubeRun::center_entry_time at the search dt (the objective): the estimate of the closed
  // loop's reach time; -1 when the centre was outside T at the cap.
  double reach_estimate = -1.0;
  double tube_reach_time = -1.0;  // s, TubeRun::reach_time; -1 when the tube never lay inside T
  CertificateFigures certificate;
  std::vector<FeasibilityCondition> limits;  // CheckLimits
  bool within_limits = true;                 // every row of `limits` holds
};

struct Progress {
  const char* phase = "";  // "widest" (certificate only), "global" or "local" (tube runs)
  int evaluations = 0;     // of this kind: certificate evaluations or tube runs
  int budget = 0;
  double best_reach_estimate = -1.0;  // s, of the best certified candidate so far; -1 if none
  double widest_k1 = -1.0;            // phase "widest": the largest certified c_bar so far
};

struct SearchOptions {
  int evaluations = 300;                   // tube runs of the global and the local phase together
  int certificate_evaluations = 400;       // budget of the widest-tube phase (no tube runs)
  std::uint64_t seed = 1;                  // NLopt's random seed (the global phase)
  double global_fraction = 0.5;            // share of the evaluations spent by the global phase
  std::string global_algorithm = "isres";  // "isres" (GN_ISRES) or "direct" (GN_ORIG_DIRECT_L)
  double search_dt = 0.0;  // s, dt of the tube runs during the search; <= 0: SearchDt's default
  double spread = 100.0;   // see MakeSearchSpace
  DesignLimits limits;
  std::function<void(const Progress&)> on_progress;  // may be empty
  // Every evaluation: the phase ("input", "widest", "start", "global", "local"), the candidate
  // and the objective
  // (s of tube reach time, or -k1 / k1_input in phase "widest"). May be empty.
  std::function<void(const char* phase, const Candidate&, double objective)> on_evaluation;
};

// The dt of the search's tube runs: options.search_dt, or by default 10 sim.dt, at most 0.01 s
// and never finer than sim.dt (the tube's Euler steps move its reach time by < 0.1 % at 0.01 s
// in the shipped scenarios; every result is verified at sim.dt).
double SearchDt(const Scenario& scenario, const SearchOptions& options);

struct SearchResult {
  SearchSpace space;
  Candidate input;                    // the input design, evaluated like every candidate
  Candidate widest;                   // the widest certified tube (largest c_bar = k1)
  std::vector<Candidate> candidates;  // every certified candidate within the limits, best first
  int evaluations = 0;                // tube runs
  int certificate_evaluations = 0;    // certificate checks (every evaluation of every phase)
  int widest_evaluations = 0;         // of them, in the widest-tube phase
  std::string widest_status;          // NLopt's result codes, for the log
  std::string global_status;
  std::string local_status;
};

// Throws std::invalid_argument when the scenario cannot be designed by this tool (method rt_stt,
// a certificate condition that fails and depends on no tuned key, bad options).
SearchResult SearchDesign(const Scenario& input, const SearchOptions& options);

// The closed-loop check a design must pass before it is written: the sound certificate and the
// in-process closed loop at the scenario's dt meeting the task.
struct Verification {
  CertificateFigures certificate;
  std::vector<FeasibilityCondition> limits;
  RunSummary run;  // valid when `ran`
  bool ran = false;
  bool passed = false;
  std::string failure;  // why not: the certificate's failure message or the unmet criteria
};
// `limits` are checked too (CheckLimits; a failing row is named like a certificate condition).
Verification VerifyDesign(const Scenario& scenario, const DesignLimits& limits = {});

// Shortest text that reads back as the same double, with ".0" added to a whole number ("1.0").
std::string ShortestText(double value);

// The input file's YAML with the tuned keys replaced, and `name` unless it is empty (yaml-cpp:
// every other key keeps its text and flow style; comments are dropped), after `header` (each
// line prefixed with "# "). Throws YAML::Exception when the file cannot be read.
std::string DesignYaml(const std::string& input_path, const Tuning& tuning,
                       const std::vector<std::string>& header, const std::string& name = "");

}  // namespace stt::design
