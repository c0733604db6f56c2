// tapsim: tapped 2D granular bed; one equilibrium snapshot per tap into the results database.
#include <boost/program_options.hpp>

#include "gn/app/command_line.hpp"
#include "gn/app/main_wrapper.hpp"
#include "tapsim_config.hpp"
#include "tapsim_run.hpp"

namespace {

constexpr gn::app::ToolText kText{
    "tapsim",
    "Usage: tapsim [--db FILE] --gamma G --taps T [options]\n"
    "Simulates a 2D bed of disks tapped with half-sine pulses and stores every\n"
    "equilibrium packing (seq 0: the deposit, seq k: after tap k). Running the same\n"
    "command again resumes an unfinished run; a finished run is not redone.\n"
    "Output: once the run is finished (created, resumed or found finished), its id alone on\n"
    "stdout (one line), e.g. id=$(tapsim ...); messages and progress on stderr (-q: only\n"
    "warnings and errors). Exit: 0 done, 1 runtime failure, 2 bad usage or input.\n"};

int tapsim_main(int argc, char** argv) {
  gn::tapsim::Config config;
  const auto params =
      gn::app::run_param_options("run parameters (defaults from the paper)", config,
                                 [](auto& c, auto&& add) { gn::tapsim::visit_run_params(c, add); });
  boost::program_options::variables_map vm;
  if (!gn::app::parse_command_line(argc, argv, kText,
                                   {config.db, config.progress_every, config.quiet, config.resume},
                                   {}, params, vm))
    return 0;
  return gn::tapsim::run(config);
}

}  // namespace

int main(int argc, char** argv) {
  return gn::app::run_main("tapsim", [&] { return tapsim_main(argc, argv); });
}
