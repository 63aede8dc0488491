// stt-tube-generator: obstacle estimates + plant state (time base) -> stt::TubeStage -> tube;
// the stage is tube_generator.hpp's TubeGenerator, run by stt::dds::RunStage.
#include "stt/cli_options.hpp"
#include "stt/dds/topics.hpp"
#include "tube_generator.hpp"

namespace {

using stt::cli::AddChecked;

using namespace stt::dds;

int Run(const stt::Scenario& scenario, const ServiceOptions& o, const TubeGeneratorOptions& opt,
        spdlog::logger& log) {
  TubeGenerator generator(scenario, o, opt, log);
  return RunStage(generator, opt);
}

}  // namespace

int main(int argc, char** argv) {
  return RunService<TubeGeneratorOptions>(
      argc, argv, kTubeGeneratorNode, "Spatiotemporal tube generator of the STT stack (Fast DDS)",
      ServiceEndpoints{
          {kTubeTopic, kHealthTopic, kTubeCheckpointTopic},
          {kPlantStateTopic, kObstacleEstimatesTopic, kRunControlTopic, kTubeCheckpointTopic}},
      [](CLI::App& app, TubeGeneratorOptions& o) {
        AddStageOptions(app, o);
        AddChecked(app, "--resume-after", o.resume_after_s,
                   "realtime: a first plant state later than this (s after the run's start "
                   "announced by run control) means a restart in a running run; the tube then "
                   "resumes from its checkpoint, else on the plant's configuration",
                   CLI::NonNegativeNumber);
        AddChecked(app, "--tube-readers", o.tube_readers,
                   "readers of rt/stt/tube to wait for before the first tube: the controller "
                   "and the plant (1: a plant that ignores the tube; deploy/launch.sh passes 1 "
                   "with --plant none or CMD)",
                   CLI::Range(1, 100));
        AddChecked(app, "--estimates-age", o.estimates_age_s,
                   "realtime: largest |t_state - t_estimates| in s of the obstacle estimates "
                   "a tube is made with (their balls grown by obstacles.speed_bound x this "
                   "limit); beyond: no tube (the controller brakes), a fault after "
                   "--stale-fault",
                   CLI::PositiveNumber);
        AddCheckpointOptions(app, o.checkpoint);
      },
      Run);
}
