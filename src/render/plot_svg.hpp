// `armlint plot` pictures: per clip, one chart per joint and variable group, sharing the time
// axis, with the samples as dots, the loop seam at t = 1 and the events as labelled markers.
// Every curve is a <path data-joint="J" data-variable="V">, every event a
// <g data-event="TEXT" data-time="T">. Pure.
#pragma once

#include <string>
#include <vector>

#include "render/plot_data.hpp"

namespace armlint::render {

// One SVG file with every clip, one under the other.
std::string render_plot_svg(const std::string& title, const std::vector<PlotClip>& clips);

// An offline HTML page: a section (and an SVG) per clip, with a list of links to them.
std::string render_plot_html(const std::string& title, const std::vector<PlotClip>& clips);

}  // namespace armlint::render
