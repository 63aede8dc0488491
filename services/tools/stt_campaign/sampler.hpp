// The random draws of a certification campaign (stt-campaign, docs/CAMPAIGN.md): designs, plants
// and tasks drawn uniformly from fixed ranges, kept only when the sound certificate accepts them.
//
// Every draw is a deterministic function of (campaign seed, run index): the same pair gives the
// same scenario on every machine (std::mt19937_64, whose output the standard fixes, mapped to
// doubles here; no std::*_distribution, whose results are implementation-defined).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "stt/feasibility.hpp"
#include "stt/scenario.hpp"

namespace stt::campaign {

enum class CampaignPlant { kPlanar, kQuadrotor, kSpacecraft };

// The --plant spellings.
const char* ToString(CampaignPlant plant);
std::optional<CampaignPlant> PlantFromString(const std::string& name);

struct Range {
  double lo = 0.0;
  double hi = 0.0;
};

// What is drawn, uniformly in each range unless stated (u: m, or rad for the spacecraft).
struct SamplerRanges {
  const char* unit = "m";
  // Task. s uniform in the box; eta = s + distance * a uniform direction.
  Range start_coordinate;   // u, every coordinate of s (spacecraft: phi and theta)
  Range start_psi;          // rad, spacecraft only: psi of s and of eta (eta redrawn until inside)
  Range distance;           // u, ||eta - s||
  Range set_radius_factor;  // radius of S and of T, times r_max
  Range x0_offset_factor;   // ||x(0) - s||, times r_max (uniform in the ball of that radius)
  Range v0_factor;          // v(0)_i, times p_v_i
  // Tube.
  Range acting_radius;   // u, r_a
  Range r_max_factor;    // r_max / r_a
  Range r_min_factor;    // r_min / r_max
  Range nu;              // 1/u
  Range epsilon;         // u^(1/3)
  Range k1;              // u/s
  Range k2_excess;       // u/s, k2 - v_o
  Range k3;              // u/s
  Range obstacle_speed;  // u/s, v_o
  // Controller.
  Range p_v;           // u/s, every axis
  Range q_v_factor;    // q_v_i / p_v_i
  Range mu_v;          // 1/s
  Range psi_a;         // exponent a of Psi
  Range v_bar_factor;  // v_bar / (||p_v|| + c_bar + r_bar), the eqn:v_bar_feas minimum
  // Designer's bounds and the plant inside them.
  Range mass_low;           // kg (kg m^2 for the spacecraft's principal moments): the lower end
  Range mass_spread;        // upper end / lower end of the stated mass (inertia) interval
  Range damping_bound;      // N s/m (N m s/rad): stated bound; the plant's damping is in [0, it]
  Range disturbance_bound;  // N (N m), d_bar_i; the plant's disturbance bound_i is in [0, d_bar_i]
  // tau_max_i = margin_i * the certificate's required tau_i (eqn:tau_bar_feas), margin_i drawn
  // here: a box of tau_max values would be accepted rarely (the requirement spans decades over
  // these ranges) and would leave the designs near the certificate's boundary undrawn.
  Range tau_margin;
  // Obstacles (an explicit list, so the file shows them as drawn).
  int obstacles_max = 0;       // count uniform in [0, obstacles_max]
  Range obstacle_radius;       // u
  double region_margin = 0.0;  // u: centres uniform in the box around s and eta grown by this
  double psi_limit = 0.0;      // rad, spacecraft: vm_max holds for |psi| <= psi_limit (premise)
  double default_duration_cap = 0.0;  // s
};

const SamplerRanges& RangesFor(CampaignPlant plant);

// One accepted draw and what it took to get it.
struct CampaignDraw {
  std::int64_t index = 0;
  std::uint64_t draw_seed = 0;  // the generator's seed, from (campaign seed, index)
  Scenario scenario;
  FeasibilityReport report;  // the certificate's report (feasible)
  int attempts = 0;          // designs drawn for this index, the accepted one included
  Vec tau_margin;            // tau_max_i / required tau_i as drawn
  // Why the other attempts were redrawn: "certificate: <first failing condition>" or
  // "obstacles: not placeable" (an obstacle that could not keep Assumption 4 in 1000 tries).
  std::map<std::string, int> refusals;
  // Obstacle draws redrawn because they came within 2 r_a of an earlier one during the run
  // (Assumption 4 over [0, duration]) or touched the keep-out balls around s and eta at t = 0.
  std::int64_t obstacle_redraws = 0;
  // The designer's stated family the plant was drawn from, for the report.
  double mass_low = 0.0, mass_high = 0.0, damping_high = 0.0;
};

// Draws until the certificate (CheckScenarioFeasibility, sound bound, `time_model`) accepts;
// throws std::runtime_error after 100000 attempts (ranges that the certificate almost never
// accepts). `duration_s` is sim.duration, the window over which Assumption 4 is kept. With
// TimeModel::kSampled (the default) the certificate includes its sampled_funnel rows at sim.dt;
// kContinuous drops them (the paper's continuous-time certificate, for comparison only).
CampaignDraw DrawCertifiedScenario(CampaignPlant plant, std::uint64_t campaign_seed,
                                   std::int64_t index, double duration_s,
                                   TimeModel time_model = TimeModel::kSampled);

// The smallest surface gap between two constant-velocity balls over [0, duration_s].
double MinimumGapOverRun(const ExplicitObstacle& a, const ExplicitObstacle& b, double duration_s);

}  // namespace stt::campaign
