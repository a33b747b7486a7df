// crush-post: a figure is a data file and the gnuplot commands that draw it; draw() writes
// <name>.dat and <name>.gp into a folder and runs gnuplot once per format (pngcairo, svg).
#ifndef CRUSH_POST_FIGURE_H
#define CRUSH_POST_FIGURE_H

#include <string>
#include <vector>

namespace crush::post {

struct Figure {
  std::string name;     // file stem in the output folder
  std::string data;     // contents of <name>.dat
  std::string commands; // gnuplot commands after terminal/output, reading '<name>.dat'
};

// A gnuplot string literal of text (double quotes, backslash escapes).
std::string gnuplot_string(const std::string &text);

// Writes <name>.dat and <name>.gp, runs gnuplot into temporary files and renames them to
// <name>.<format>; the .gp left behind redraws the final files (cd DIR && gnuplot <name>.gp).
void draw(const std::string &dir, const Figure &figure, const std::vector<std::string> &formats);

// Draws every figure and prints the paths of the written pictures.
void draw_all(const std::string &dir, const std::vector<Figure> &figures, const std::vector<std::string> &formats);

// A whitespace-separated table with a header comment "# name(unit) name ..." (the decks'
// timeseries.txt): columns are found by their name without the unit.
struct NamedTable {
  std::string path;
  std::vector<std::string> names;  // without units
  std::vector<std::vector<double>> rows;
  bool has(const std::string &name) const;
  // Index of a column; throws naming the file and the column when it is missing.
  std::size_t column(const std::string &name, const std::string &why) const;
};
NamedTable read_named_table(const std::string &path);

// The energy budget of docs/model.md §8 over time (the e_* columns and energy_residual of a deck's
// timeseries.txt): energy_budget.png/svg, titled with the run's scene (run_scene_title; "" for none).
Figure energy_budget_figure(const NamedTable &series, const std::string &scene);

}  // namespace crush::post

#endif
