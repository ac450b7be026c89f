#pragma once
// The figures of one run (the report's Figs. 4.1-4.6), drawn from the model and the run's
// trace as standalone SVG text. Deterministic: the same model and trace give the same bytes.

#include <string>
#include <vector>

#include "engine/model.h"
#include "engine/plot/chart.h"
#include "engine/plot/geometry.h"
#include "engine/run.h"

namespace mrcov::plot {

struct FigureOptions {
  // Prefix of every id inside the figures (clip paths): figures of different runs on one page
  // need different prefixes. Letters, digits, '-' and '_' only; others become '-'.
  std::string id = "run";
  // What the run is, e.g. "reference scenario, modified, seed 0": each figure's subtitle.
  std::string subtitle;
};

// The first trace row at which every obstacle is inactive (its nominal path has left the
// bound), or -1: never, or no obstacles.
int ObstacleExitRow(const engine::Trace& trace);

// The density (eq. 3.9, means drifted to `time`) at the centres of an nx x ny grid over the
// bound's bounding box.
Grid DensityGrid(const engine::Model& model, int nx, int ny, double time = 0.0);

// The exact Voronoi cells of the robots' positions in the trace's last row, one per robot.
// The model's static obstacles as grey shapes, to be added to a group clipped to the bound;
// nothing (an empty group) without any.
Element StaticObstacleShapes(const Frame& frame, const engine::Model& model);

std::vector<Polygon> FinalVoronoiCells(const engine::Model& model, const engine::Trace& trace);

// (a) The arena (Figs. 4.1, 4.6): bound, density heat map and contours, final Voronoi cells,
// trajectories (class "trajectory", one per robot), start markers, final positions as discs of
// the true radius, final goals, the obstacles' paths and final discs, collision points.
std::string ArenaSvg(const engine::Model& model, const engine::Trace& trace,
                     const FigureOptions& options = {});
// (b) The density alone (Fig. 4.2): heat map, contours, colour bar, at time 0.
std::string DensitySvg(const engine::Model& model, const FigureOptions& options = {});
// (c) Position error against time (Fig. 4.3), with the obstacle's exit, epsilon and the
// completion of coverage marked.
std::string PositionErrorSvg(const engine::Model& model, const engine::Trace& trace,
                             const FigureOptions& options = {});
// (c) Objective H (eq. 3.10) against time (Fig. 4.4), with the obstacle's exit marked.
std::string ObjectiveSvg(const engine::Model& model, const engine::Trace& trace,
                         const FigureOptions& options = {});
// (d) Cumulative collisions (iterations in contact) per robot against time (Fig. 4.5).
std::string CollisionsSvg(const engine::Model& model, const engine::Trace& trace,
                          const FigureOptions& options = {});

struct NamedFigure {
  std::string name;     // file stem: "arena", "density", "error", "objective", "collisions"
  std::string caption;  // one sentence for a page
  std::string svg;
};

// All five figures of a run, in that order.
std::vector<NamedFigure> RunFigures(const engine::Model& model, const engine::Trace& trace,
                                    const FigureOptions& options = {});

// `id` with every character other than letters, digits, '-' and '_' replaced by '-' (and
// "run" when empty): safe as an XML id and inside a JavaScript string.
std::string SanitiseId(const std::string& id);

// Throws std::invalid_argument unless the trace has at least one row, the model's robot and
// obstacle counts, and consistent array sizes.
void CheckTrace(const engine::Model& model, const engine::Trace& trace);

}  // namespace mrcov::plot
