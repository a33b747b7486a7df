// crush-post: product measures, batch statistics, plots, event summaries and fragment pictures
// from the files a liggghts-crush run writes (see post/README.md).
#include "post/post.h"
#include "post/run_ledger.h"

#include "model/version.h"

#include <iostream>
#include <stdexcept>

// Exit status (post/README.md): 0 done (also --help), 1 an input file is bad or from an incomplete
// run, or an output cannot be written, 2 the command line is wrong (CLI11's parse errors, whose own
// codes 105, 106, 109, ... are not documented anywhere a user would look).
int main(int argc, char **argv) {
  crush::post::set_command_line(argc, argv);
  CLI::App app{"crush-post " + std::string(crush::version()) +
               ": bins the fragments of liggghts-crush runs into product measures, tables and plots"};
  app.require_subcommand(1);
  app.fallthrough();  // --allow-incomplete may follow the subcommand's own options
  app.add_flag_callback("--allow-incomplete", [] { crush::post::set_allow_incomplete(true); },
                        "also read ledgers of interrupted runs and of run folders marked FAILED (with a warning)");
  crush::post::setup_product(app);
  crush::post::setup_batch(app);
  crush::post::setup_plot(app);
  crush::post::setup_events(app);
  crush::post::setup_shapes(app);
  crush::post::setup_series(app);
  crush::post::setup_stream(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError &e) {
    const int cli_status = app.exit(e);  // prints the help or the message
    return cli_status == 0 ? 0 : 2;
  } catch (const crush::post::ExitStatus &e) {
    return e.code;
  } catch (const std::exception &e) {
    std::cerr << "crush-post: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
