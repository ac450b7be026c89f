#pragma once
// The animated replay of a run, as self-contained HTML (inline SVG, inline JavaScript, the
// trace embedded as a compact literal; nothing is fetched), and a standalone page of one run.
//
// Composing a page: put ReplayAssets() once anywhere in the page, then any number of
// ReplayFragment()s with distinct ids, in any order relative to the assets. A fragment's
// container carries data-frame (the frame shown) and data-playing ("true" while playing).
// Opening a page with "#autoplay" in its URL starts every replay on it.

#include <string>

#include "engine/model.h"
#include "engine/plot/figures.h"
#include "engine/run.h"

namespace mrcov::plot {

// The replay's stylesheet and script, once per page: "<style>...</style><script>...</script>".
std::string ReplayAssets();

// One replay: a <div class="mrcov-replay" id="<id>"> with its SVG view, controls (play/pause,
// a time slider, speed) and a <script> registering its data. Robots (true radius), their
// trails and goals, the obstacles and the Voronoi cells (computed per frame in the page by
// clipping the bound with the perpendicular bisectors) move over time. A trace of more than
// `max_frames` rows is shown at every s-th row (and the last), s the smallest stride that
// fits; a frame then shows a contact that happened in any row since the previous frame.
std::string ReplayFragment(const engine::Model& model, const engine::Trace& trace,
                           const std::string& id, int max_frames = 1001);

// The five figures of a run inline, each in a <figure> with its caption, in a
// <div class="mrcov-figures">. Ids inside are prefixed by `options.id`.
std::string RunFiguresHtml(const engine::Model& model, const engine::Trace& trace,
                           const FigureOptions& options);

// The page's base stylesheet (a <style> element), shared by run and study pages.
std::string PageStyle();

struct RunPageOptions {
  std::string title = "mrcov run";
  std::string description;  // one paragraph under the title (plain text, escaped)
  std::string id = "run";   // prefix of ids on the page
};

// A whole standalone HTML page of one run: title, description, the replay, the figures.
std::string RunPage(const engine::Model& model, const engine::Trace& trace,
                    const RunPageOptions& options = {});

}  // namespace mrcov::plot
