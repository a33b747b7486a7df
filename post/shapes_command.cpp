// crush-post shapes LEDGER: the fragments as their polyhedra at their final positions and
// orientations (.vtp for ParaView, VTK's XML writer), a PNG of the fragment cloud coloured by size,
// and a gallery PNG: the fragments side by side by size, seen from above to scale, with a scale bar;
// rendered off-screen with VTK. Debian's VTK 9.1 renders through X only, so without a DISPLAY the
// command runs itself again under `xvfb-run -a` (package xvfb).
#include "post/post.h"
#include "post/run_ledger.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCubeSource.h>
#include <vtkTextActor.h>
#include <vtkCellData.h>
#include <vtkDataSetSurfaceFilter.h>
#include <vtkDelaunay3D.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextProperty.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnstructuredGrid.h>
#include <vtkWindowToImageFilter.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>

namespace crush::post {
namespace {

// The convex hull of one body's vertices placed in the world frame, as triangles.
vtkSmartPointer<vtkPolyData> body_hull(const std::vector<Eigen::Vector3d> &vertices, const LedgerRow &row) {
  vtkNew<vtkPoints> points;
  for (const Eigen::Vector3d &v : vertices) {
    const Eigen::Vector3d w = row.position + row.orientation * v;
    points->InsertNextPoint(w.x(), w.y(), w.z());
  }
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(points);
  vtkNew<vtkDelaunay3D> delaunay;  // alpha 0: the tetrahedra fill the convex hull
  delaunay->SetInputData(cloud);
  delaunay->SetTolerance(1e-6);
  vtkNew<vtkDataSetSurfaceFilter> surface;
  surface->SetInputConnection(delaunay->GetOutputPort());
  surface->Update();
  vtkSmartPointer<vtkPolyData> hull = surface->GetOutput();
  if (vertices.size() < 4 || hull->GetNumberOfPolys() < 4)
    throw std::runtime_error("shapes: the vertices of body id " + std::to_string(row.id) +
                             " do not span a solid (" + std::to_string(vertices.size()) + " vertices)");
  return hull;
}

vtkSmartPointer<vtkPolyData> fragment_polydata(const Ledger &ledger, const BodyShapes &shapes,
                                               const std::string &shapes_path, SizeDefinition size) {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkTypeInt64Array> id, parent;
  vtkNew<vtkIntArray> generation;
  vtkNew<vtkDoubleArray> size_m, mass;
  id->SetName("id");
  parent->SetName("parent");
  generation->SetName("generation");
  size_m->SetName(("size_" + to_string(size) + "_m").c_str());
  mass->SetName("mass_kg");
  for (const LedgerRow &row : ledger.rows) {
    if (row.kind == LedgerKind::fines) continue;  // bodies, retired or lost, have shapes
    const auto found = shapes.find(row.id);
    if (found == shapes.end())
      throw std::runtime_error(shapes_path + ": no vertices for body id " + std::to_string(row.id) + " of the ledger");
    const vtkSmartPointer<vtkPolyData> hull = body_hull(found->second, row);
    const vtkIdType offset = points->GetNumberOfPoints();
    for (vtkIdType i = 0; i < hull->GetNumberOfPoints(); ++i) points->InsertNextPoint(hull->GetPoint(i));
    vtkCellArray *cells = hull->GetPolys();
    const vtkIdType *cell = nullptr;
    vtkIdType n = 0;
    for (cells->InitTraversal(); cells->GetNextCell(n, cell);) {
      std::vector<vtkIdType> shifted(cell, cell + n);
      for (vtkIdType &k : shifted) k += offset;
      polys->InsertNextCell(n, shifted.data());
      id->InsertNextValue(row.id);
      parent->InsertNextValue(row.parent);
      generation->InsertNextValue(row.generation);
      size_m->InsertNextValue(size == SizeDefinition::d_eq ? row.d_eq : row.d_sieve);
      mass->InsertNextValue(row.mass);
    }
  }
  if (polys->GetNumberOfCells() == 0) throw std::runtime_error("shapes: the ledger has no body rows to draw");
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->SetPolys(polys);
  data->GetCellData()->AddArray(id);
  data->GetCellData()->AddArray(parent);
  data->GetCellData()->AddArray(generation);
  data->GetCellData()->AddArray(size_m);
  data->GetCellData()->AddArray(mass);
  data->GetCellData()->SetActiveScalars(size_m->GetName());
  return data;
}

void write_vtp(vtkPolyData *data, const std::string &path) {
  const std::string tmp = path + ".tmp";
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetFileName(tmp.c_str());
  writer->SetInputData(data);
  writer->SetDataModeToAppended();
  if (writer->Write() != 1 || std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot write " + path);
  }
}

// The ledger's bodies moved into a gallery: in rows by decreasing size, each in its own body frame
// (as shapes.csv gives it) on a grid of pitch 1.25 x the largest extent; fines rows left out. Sets
// the pitch (m).
Ledger gallery_ledger(const Ledger &ledger, const BodyShapes &shapes, double &pitch) {
  Ledger out;
  out.header = ledger.header;
  double extent = 0.0;
  for (const LedgerRow &row : ledger.rows) {
    if (row.kind == LedgerKind::fines) continue;
    out.rows.push_back(row);
    if (const auto found = shapes.find(row.id); found != shapes.end())
      for (const Eigen::Vector3d &v : found->second) extent = std::max(extent, 2.0 * v.norm());
  }
  std::sort(out.rows.begin(), out.rows.end(), [](const LedgerRow &a, const LedgerRow &b) { return a.mass > b.mass; });
  pitch = 1.25 * std::max(extent, 1e-6);
  const int columns = std::max(1, static_cast<int>(std::ceil(std::sqrt(1.5 * out.rows.size()))));
  for (std::size_t i = 0; i < out.rows.size(); ++i) {
    out.rows[i].position = Eigen::Vector3d(pitch * static_cast<double>(i % columns),
                                           -pitch * static_cast<double>(i / columns), 0.0);
    out.rows[i].orientation = Eigen::Quaterniond::Identity();
  }
  return out;
}

// A scale bar below the gallery: a bar of a round length (1, 2 or 5 x 10^k mm, about a third of a
// row's width) and its label.
struct ScaleBar {
  vtkNew<vtkActor> bar;
  vtkNew<vtkTextActor> label;
};

void add_scale_bar(vtkRenderer *renderer, vtkPolyData *data, ScaleBar &scale) {
  double b[6];
  data->GetBounds(b);
  const double wanted = (b[1] - b[0]) / 3.0;
  const double decade = std::pow(10.0, std::floor(std::log10(wanted)));
  double length = decade;
  for (double f : {2.0, 5.0, 10.0})
    if (f * decade <= wanted) length = f * decade;
  vtkNew<vtkCubeSource> box;
  const double height = 0.04 * length;
  const double y = b[2] - 0.15 * (b[3] - b[2] + length);
  box->SetBounds(b[0], b[0] + length, y - height, y + height, b[5], b[5] + height);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(box->GetOutputPort());
  scale.bar->SetMapper(mapper);
  scale.bar->GetProperty()->SetColor(0, 0, 0);
  renderer->AddActor(scale.bar);
  char text[64];
  std::snprintf(text, sizeof text, "%g mm", 1e3 * length);
  scale.label->SetInput(text);
  scale.label->GetTextProperty()->SetColor(0, 0, 0);
  scale.label->GetTextProperty()->SetFontSize(18);
  scale.label->GetPositionCoordinate()->SetCoordinateSystemToWorld();
  scale.label->GetPositionCoordinate()->SetValue(b[0] + length * 1.1, y - 2.0 * height, b[5]);
  renderer->AddActor2D(scale.label);
}

void render_png(vtkPolyData *data, const std::string &path, int width, int height, const std::string &title,
                bool gallery = false) {
  double range[2];
  data->GetCellData()->GetScalars()->GetRange(range);
  if (range[1] <= range[0]) range[1] = range[0] * 1.01 + 1e-12;
  vtkNew<vtkLookupTable> colours;
  colours->SetHueRange(0.667, 0.0);
  colours->SetTableRange(1e3 * range[0], 1e3 * range[1]);
  colours->Build();
  // Colour in mm for a readable scale bar.
  vtkNew<vtkPolyData> shown;
  shown->ShallowCopy(data);
  vtkNew<vtkDoubleArray> size_mm;
  size_mm->SetName("size (mm)");
  vtkDataArray *size_m = data->GetCellData()->GetScalars();
  for (vtkIdType i = 0; i < size_m->GetNumberOfTuples(); ++i) size_mm->InsertNextValue(1e3 * size_m->GetTuple1(i));
  shown->GetCellData()->SetScalars(size_mm);

  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(shown);
  mapper->SetLookupTable(colours);
  mapper->SetScalarModeToUseCellData();
  mapper->UseLookupTableScalarRangeOn();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->EdgeVisibilityOn();
  actor->GetProperty()->SetEdgeColor(0.15, 0.15, 0.15);
  vtkNew<vtkScalarBarActor> bar;
  bar->SetLookupTable(colours);
  bar->SetTitle(title.c_str());
  bar->GetTitleTextProperty()->SetColor(0, 0, 0);
  bar->GetLabelTextProperty()->SetColor(0, 0, 0);
  bar->SetNumberOfLabels(5);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->AddActor2D(bar);
  renderer->SetBackground(1, 1, 1);
  ScaleBar scale;
  if (gallery) {  // from above, to scale
    add_scale_bar(renderer, data, scale);
    renderer->GetActiveCamera()->ParallelProjectionOn();
    renderer->ResetCamera();
  } else {
    renderer->ResetCamera();
    renderer->GetActiveCamera()->Azimuth(30);
    renderer->GetActiveCamera()->Elevation(25);
    renderer->ResetCamera();
  }
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->AddRenderer(renderer);
  window->SetSize(width, height);
  window->Render();
  vtkNew<vtkWindowToImageFilter> image;
  image->SetInput(window);
  image->ReadFrontBufferOff();
  image->Update();
  const std::string tmp = path + ".tmp";
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(tmp.c_str());
  writer->SetInputConnection(image->GetOutputPort());
  writer->Write();
  if (!std::filesystem::exists(tmp) || std::filesystem::file_size(tmp) == 0 ||
      std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot write " + path);
  }
}

}  // namespace

void setup_shapes(CLI::App &app) {
  struct Options {
    std::string ledger, shapes, vtp, png, gallery, size = "d_eq";
    int width = 1000, height = 750;
  };
  auto o = std::make_shared<Options>();
  CLI::App *cmd = app.add_subcommand("shapes", "fragments as polyhedra (.vtp for ParaView) and a PNG coloured by size");
  cmd->add_option("LEDGER", o->ledger, "ledger.csv of a run")->required()->check(CLI::ExistingFile);
  cmd->add_option("--shapes", o->shapes, "shapes.csv (default: beside the ledger)");
  cmd->add_option("--vtp", o->vtp, "write the fragment polyhedra to FILE.vtp");
  cmd->add_option("--png", o->png, "render the fragment cloud off-screen to FILE.png");
  cmd->add_option("--gallery", o->gallery,
                  "render the fragments side by side by size, from above to scale with a scale bar, to FILE.png");
  cmd->add_option("--size", o->size, "size shown and coloured: d_eq or d_sieve")
      ->check(CLI::IsMember({"d_eq", "d_sieve"}))
      ->capture_default_str();
  cmd->add_option("--width", o->width, "PNG width in pixels")->check(CLI::Range(64, 8192))->capture_default_str();
  cmd->add_option("--height", o->height, "PNG height in pixels")->check(CLI::Range(64, 8192))->capture_default_str();
  cmd->callback([o] {
    if (o->vtp.empty() && o->png.empty() && o->gallery.empty())
      throw std::runtime_error("shapes: give --vtp FILE, --png FILE, --gallery FILE or several");
    const char *display = std::getenv("DISPLAY");
    if ((!o->png.empty() || !o->gallery.empty()) && (!display || !*display) && !std::getenv("CRUSH_POST_UNDER_XVFB")) {
      setenv("CRUSH_POST_UNDER_XVFB", "1", 1);
      std::vector<std::string> argv = {"xvfb-run", "-a"};
      const std::vector<std::string> &self = command_line();
      argv.push_back(std::filesystem::canonical("/proc/self/exe").string());
      argv.insert(argv.end(), self.begin() + 1, self.end());
      const int status = run_program(argv);
      if (status != 0) throw ExitStatus{status};
      return;
    }
    const std::string shapes_path =
        o->shapes.empty() ? (std::filesystem::path(o->ledger).parent_path() / "shapes.csv").string() : o->shapes;
    const Ledger ledger = read_run_ledger(o->ledger);
    const BodyShapes shapes = read_shapes(shapes_path);
    const SizeDefinition size = parse_size_definition(o->size);
    const vtkSmartPointer<vtkPolyData> data = fragment_polydata(ledger, shapes, shapes_path, size);
    if (!o->vtp.empty()) {
      write_vtp(data, o->vtp);
      std::cout << o->vtp << ": " << data->GetNumberOfPolys() << " triangles\n";
    }
    if (!o->png.empty()) {
      render_png(data, o->png, o->width, o->height, to_string(size) + " (mm)");
      std::cout << o->png << "\n";
    }
    if (!o->gallery.empty()) {
      double pitch = 0.0;
      const Ledger laid_out = gallery_ledger(ledger, shapes, pitch);
      const vtkSmartPointer<vtkPolyData> shown = fragment_polydata(laid_out, shapes, shapes_path, size);
      render_png(shown, o->gallery, o->width, o->height, to_string(size) + " (mm)", true);
      std::cout << o->gallery << "\n";
    }
  });
}

}  // namespace crush::post
