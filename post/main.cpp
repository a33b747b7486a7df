// crush-post: product measures, batch statistics, plots, event summaries and fragment pictures
// from the files a liggghts-crush run writes (see post/README.md).
#include "post/post.h"

#include "model/version.h"

#include <iostream>
#include <stdexcept>

int main(int argc, char **argv) {
  crush::post::set_command_line(argc, argv);
  CLI::App app{"crush-post " + std::string(crush::version()) +
               ": bins the fragments of liggghts-crush runs into product measures, tables and plots"};
  app.require_subcommand(1);
  crush::post::setup_product(app);
  crush::post::setup_batch(app);
  crush::post::setup_plot(app);
  crush::post::setup_events(app);
  crush::post::setup_shapes(app);
  crush::post::setup_series(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError &e) {
    return app.exit(e);
  } catch (const crush::post::ExitStatus &e) {
    return e.code;
  } catch (const std::exception &e) {
    std::cerr << "crush-post: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
