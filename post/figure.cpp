// crush-post: figures drawn by gnuplot from data files written beside them, and the reader of the
// decks' named-column tables (timeseries.txt).
#include "post/figure.h"

#include "post/post.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace crush::post {

std::string gnuplot_string(const std::string &text) {
  std::string q = "\"";
  for (char c : text) {
    if (c == '\n') {
      q += "\\n";
      continue;
    }
    if (c == '"' || c == '\\') q += '\\';
    q += c;
  }
  return q + "\"";
}

void draw(const std::string &dir, const Figure &f, const std::vector<std::string> &formats) {
  std::vector<OutputFile> files = {{dir + "/" + f.name + ".dat", f.data}};
  auto script_for = [&](const std::string &suffix) {
    std::string script = "# gnuplot script written by crush-post; run in this folder: gnuplot " + f.name + ".gp\n";
    for (const std::string &fmt : formats) {
      script += fmt == "png" ? "set terminal pngcairo size 900,600 font 'sans,11'\n"
                             : "set terminal svg size 900,600 font 'sans,11'\n";
      script += "set output '" + f.name + "." + fmt + suffix + "'\n" + f.commands + "unset output\n";
    }
    return script;
  };
  files.push_back({dir + "/" + f.name + ".gp", script_for(".tmp")});
  write_outputs(files);
  if (run_program({"gnuplot", f.name + ".gp"}, dir) != 0)
    throw std::runtime_error("gnuplot failed on " + dir + "/" + f.name + ".gp");
  for (const std::string &fmt : formats) {
    const std::string done = dir + "/" + f.name + "." + fmt;
    if (std::rename((done + ".tmp").c_str(), done.c_str()) != 0)
      throw std::runtime_error("gnuplot wrote no " + done);
  }
  write_outputs({{dir + "/" + f.name + ".gp", script_for("")}});
}

void draw_all(const std::string &dir, const std::vector<Figure> &figures, const std::vector<std::string> &formats) {
  std::filesystem::create_directories(dir);
  for (const Figure &f : figures) {
    draw(dir, f, formats);
    for (const std::string &fmt : formats) std::cout << dir << "/" << f.name << "." << fmt << "\n";
  }
}

bool NamedTable::has(const std::string &name) const {
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::size_t NamedTable::column(const std::string &name, const std::string &why) const {
  const auto at = std::find(names.begin(), names.end(), name);
  if (at == names.end()) throw std::runtime_error(path + ": no column " + name + " (" + why + ")");
  return static_cast<std::size_t>(at - names.begin());
}

NamedTable read_named_table(const std::string &path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  NamedTable table;
  table.path = path;
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string &line = lines[i];
    const int number = static_cast<int>(i + 1);
    std::istringstream words(line);
    if (!line.empty() && line[0] == '#') {
      if (!table.names.empty()) continue;
      std::string word;
      words >> word;  // '#'
      while (words >> word) table.names.push_back(word.substr(0, word.find('(')));
      continue;
    }
    std::vector<double> values;
    for (std::string word; words >> word;) {
      char *end = nullptr;
      values.push_back(std::strtod(word.c_str(), &end));
      if (*end != '\0') throw std::runtime_error(path + ":" + std::to_string(number) + ": not a number: " + word);
    }
    if (values.empty()) continue;
    if (values.size() < table.names.size() && i + 1 == lines.size()) break;  // a running deck's last row
    if (values.size() < table.names.size())
      throw std::runtime_error(path + ":" + std::to_string(number) + ": " + std::to_string(values.size()) +
                               " values, the header names " + std::to_string(table.names.size()) +
                               " (an interrupted row?)");
    table.rows.push_back(std::move(values));
  }
  if (table.names.empty()) throw std::runtime_error(path + ": no header line '# name(unit) ...'");
  if (table.rows.empty()) throw std::runtime_error(path + ": no rows");
  return table;
}

}  // namespace crush::post
