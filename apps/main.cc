// castbench: the command line (thin: parse, call, print). DESIGN.md holds the contract:
// --json prints one JSON object on stdout; errors go to stderr as "castbench: error: ..."
// with exit code 2 (bad input or usage) or 1 (internal failure).
#include <glog/logging.h>

#include <iostream>

#include "apps/cli.h"
#include "datasets/format_error.h"

int main(int argc, char** argv) {
  using namespace castbench;
  // Ceres logs some terminations through glog at ERROR whatever its logging_type; every method
  // reads the solver's summary and reports its own termination, so glog stays quiet.
  FLAGS_minloglevel = google::GLOG_FATAL;
  google::InitGoogleLogging(argv[0]);
  CLI::App app{"castbench: point-cloud feature recognition and inspection planning benchmark"};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "Print help for every verb");
  cli::AddListVerb(app);
  cli::AddPlanVerb(app);
  cli::AddFitCylinderVerb(app);
  cli::AddEvaluateVerb(app);
  cli::AddReportVerb(app);
  cli::AddFitCircleVerb(app);
  cli::AddFitPlaneVerb(app);
  cli::AddGenerateVerb(app);
  cli::AddDetectHolesVerb(app);
  cli::AddCalibrateCameraVerbs(app);
  cli::AddCalibrateHandEyeVerb(app);
  cli::AddMergeVerb(app);
  cli::AddDetectFeaturesVerb(app);
  cli::AddInspectVerb(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "castbench: error: " << e.what() << "\n(run 'castbench --help')" << std::endl;
    return 2;
  } catch (const cli::UsageError& e) {
    std::cerr << "castbench: error: " << e.what() << std::endl;
    return 2;
  } catch (const datasets::FormatError& e) {
    std::cerr << "castbench: error: " << e.what() << std::endl;
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "castbench: error: " << e.what() << std::endl;
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "castbench: error: internal: " << e.what() << std::endl;
    return 1;
  }
  return 0;
}
