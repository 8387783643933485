#pragma once
// Report document model: modules add sections (paragraphs, tables, figures, assumption notes); writers render
// Markdown (+ SVG figures from a FigureRenderer), plain text and a JSON dump of every figure's data. Modules never
// print.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace dtes::report {

struct Series {
  std::string name;
  std::vector<double> x, y;
  bool points = false;  // markers instead of a line
  bool muted = false;   // drawn in light grey (context behind the data: an optimizer's infeasible designs)
  bool open = false;    // points as open circles: a bound beside filled data, or points over a line left visible
  int color = -1;       // palette index 0–7 (a population's fixed colour across figures); −1: by the series' place
  // Intervals: each run of points between NaNs an interval (an error bar), its two ends drawn as caps across it over
  // every series' points, so that an interval shorter than a point's glyph (a Wilson interval at P = 0 or 1) shows.
  bool caps = false;
};

// A reference line a caption promises (a phase time, a threshold, a design value, a percentile): drawn dashed across
// the plot and named in the legend, so it never needs a text label on the data.
struct Marker {
  enum class Axis { x, y };  // x: a vertical line at x = value; y: a horizontal line at y = value
  Axis axis = Axis::x;
  double value = 0;
  std::string label;
};

// A shaded region between two curves (an uncertainty band: e.g. survival at the environment's 5 % and 95 % points),
// drawn under the series in a light tint of the series colour `color` (0-based series index) and named in the legend.
struct Band {
  std::string name;
  std::vector<double> x, low, high;
  std::size_t color = 0;
};

// A filled contour map of one result over two swept fields (a two-parameter trade, issue #15): z[i][j] is the value at
// (x[i], y[j]), NaN where the point failed or has no number (its cells are left unfilled, grey). The figure's x/y
// labels and log flags name the axes; z_label (with unit) titles the colour bar. Levels are "nice" (1-2-5 steps),
// log-spaced when log_z (contouring log10 z, the bar labelled in the real values).
struct ContourField {
  std::vector<double> x, y;            // the grid, ascending
  std::vector<std::vector<double>> z;  // z[i][j] at (x[i], y[j]), i over x
  std::string z_label;
  bool log_z = false;
  std::optional<std::pair<double, double>> design;  // the mission's own (x, y): a black cross, named in the legend
  std::string design_label;                         // e.g. "design: 30000 m, 2 × 10⁻⁴ m"
};

// A logarithmic axis is drawn over at most this many decades below its data's top (plus a 3 % margin); lower values
// run off the frame's bottom, and a figure that may have them says so in its caption.
constexpr double kMaxLogDecades = 12;

struct Figure {
  std::string id;  // file stem: figures/<id>.svg; unique within a document
  std::string title;
  std::string x_label, y_label;  // with units, e.g. "time [s]"
  std::vector<Series> series;
  bool log_x = false, log_y = false;
  bool equal_axes = false;  // same scale on both axes (loci)
  std::string caption;
  std::vector<Marker> markers;  // drawn after the series, in black dashes, each with its legend entry
  std::vector<Band> bands{};    // drawn before the series, each with its legend entry
  std::optional<ContourField> contour = std::nullopt;  // set: the figure is this map (series and markers unused)
  // x holds calendar time as decimal years (Julian years of 365.25 days from 1970-01-01T00:00Z): the axis is labelled
  // with dates (month ticks under two years, years above), never with rounded decimal years (issue #25 item 1).
  bool x_dates = false;
  // Set: the y axis is categorical (a tornado's inputs, a success chart's criteria): each name is written at its y
  // on the left of the frame instead of numeric ticks (issue #25 item 7).
  std::vector<std::pair<double, std::string>> y_names{};
  // A logarithmic axis spans at most this many decades below its top (a figure whose question lives in the upper
  // decades, survival against a 90 % target, asks for fewer).
  double log_decades = kMaxLogDecades;
  // A line under the title, at 0.8 of its size: what the plotted values stand on when the title's words do not say
  // it (a trade study's lifetime: "intact system: solar-cycle Monte Carlo median (…)").
  std::string subtitle{};
};

// Something the reader must see before the numbers (slack while "stable", a mission longer than the orbit lasts, a
// model outside its fit, ...): the report's Warnings section at the top, and the JSON's `warnings` array.
struct Warning {
  std::string code;     // stable identifier, e.g. "lifetime_shorter_than_mission"
  std::string message;  // one sentence, with the numbers
  std::string path;     // the mission's JSON path it concerns, e.g. "/lifetime"
};

struct Table {
  std::string caption;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

struct Paragraph { std::string text; };
// An assumption or model choice with its source; also collected into the document's assumptions list.
struct Note { std::string text; };

using Block = std::variant<Paragraph, Table, Figure, Note>;

struct Section {
  std::string title;
  std::vector<Block> blocks;
  Section& paragraph(std::string text);
  Section& note(std::string text);
  Section& table(Table t);
  Section& figure(Figure f);
};

struct Document {
  std::string title;
  std::vector<std::string> preamble;  // paragraphs before the first section
  std::vector<Warning> warnings;      // rendered as a "Warnings" section before the first section (when any)
  std::vector<Section> sections;
  Section& add_section(std::string title);
};

// The title a figure is drawn with: its axes' units as the renderer draws them (dtes::render's figure_as_drawn:
// "… vs deployed tether length [km]" where the figure's data are in metres). The Markdown's alt text and the text's
// figure line name a figure by it, so that they say the unit the figure shows; empty: the figure's own title.
using FigureTitle = std::function<std::string(const Figure&)>;

// drawn_title: each figure's alt text (write_report's; empty: the figure's own title).
std::string to_markdown(const Document& doc, const std::string& figure_dir = "figures",
                        const FigureTitle& drawn_title = {});
// figure_files: the figures are written beside the text (a report directory: "-> figures/ID.svg"); false for a
// command's text on stdout, which writes none ("in the report: dtes report"). drawn_title as to_markdown's.
std::string to_text(const Document& doc, bool figure_files = true, const FigureTitle& drawn_title = {});
// One self-contained HTML page: inline CSS, each figure's SVG (figure_svg(id) gives its text) inlined, no external
// resource, so it opens in a browser from anywhere.
std::string to_html(const Document& doc, const std::function<std::string(const Figure&)>& figure_svg);
nlohmann::json warnings_json(const std::vector<Warning>& warnings);  // [{code, message, path}]
nlohmann::json figures_json(const Document& doc);  // {"figures":[{id,title,x_label,...,series:[{name,x,y}]}]}

// Draws one figure as SVG text. The core has no plotting library: dtes::render (dtes/report_svg.hpp) supplies
// figure_svg drawn by PLplot, and a write_report overload that uses it.
using FigureRenderer = std::function<std::string(const Figure&)>;

// Writes DIR/STEM.md, DIR/STEM.txt, DIR/STEM.html, DIR/STEM.json and DIR/figures/<id>.svg (from figure_svg); every file goes to a
// temporary name first and is renamed into place, so a failure leaves no half-written output. The JSON keeps each
// figure's own title, labels and data (the modules' units).
void write_report(const Document& doc, const std::filesystem::path& dir, const std::string& stem,
                  const FigureRenderer& figure_svg, const FigureTitle& drawn_title = {});

// Indices (ascending) of about n of `size` samples, so figures of long time series stay small: the samples are cut
// into buckets of consecutive indices and each bucket keeps, for every key (a plotted quantity of sample i), the
// samples where it is least and greatest, so a narrow spike (a tension peak of a few samples) is never striden over.
// The first and last samples are always kept; `size` ≤ n keeps every sample.
using ThinKey = std::function<double(std::size_t)>;
std::vector<std::size_t> thin_indices(std::size_t size, std::size_t n, const std::vector<ThinKey>& keys);

// The unit a linear length axis in metres (its label ends " [m]") is drawn in: millimetres when its finite values
// all lie below 10 cm, kilometres when one reaches 10 km (PLplot would write "(x10⁴)"), else metres; a log axis
// keeps metres (its ticks are decades). The renderer converts such an axis's values and label; a label that quotes
// its values (a design line, a legend key) asks this to say them in the unit the axis shows.
enum class LengthUnit { m, mm, km };
LengthUnit length_axis_unit(const std::string& label, bool log_axis, const std::vector<double>& values);
double per_metre(LengthUnit u);     // 1, 10³ or 10⁻³: the value in that unit is metres × this
const char* unit_name(LengthUnit u);  // "m", "mm", "km"

// The unit an axis labelled "… [unit]" is drawn in, when not its label's, and the factor its values take (the value
// drawn is the value × factor): a length in metres as length_axis_unit says; an axis in days whose values reach two
// years in years of 365.25 days, linear or log (an orbit lifetime of 5 000 days reads as 13.7 years, as an analyst
// quotes it, and the 5- and 25-year limits' lines sit at 5 and 25 on a log axis's decades of years). The renderer
// converts an axis (or a map's colour bar) so, and a text
// that names the axis's unit or quotes its values (a caption's contour levels, a design value) asks this.
struct ShownUnit {
  std::string unit;
  double factor = 1;
};
std::optional<ShownUnit> shown_unit(const std::string& label, bool log_axis, const std::vector<double>& values);
// The label with the unit in its last "[…]" replaced: ("deployed tether length [m]", "km") → "… [km]".
std::string label_in_unit(const std::string& label, const std::string& unit);

// The one number formatting of every report table and sentence (issue #15): `sig` significant digits, no trailing
// noise, Unicode typography: "0.75", "−2.92", "1.25 × 10⁻⁷", "∞". Fixed notation from 10⁻³ up to 10⁶.
std::string num(double v, int sig = 4);
// A probability: num(p, sig), and "< 10⁻¹²" below 10⁻¹² (digits there mean nothing: exp(−N) for N in the hundreds).
std::string probability(double p, int sig = 3);
// "1 strand", "2 strands": the count and the noun in the right number (plural: singular + "s" unless given).
std::string count_of(long long n, const std::string& singular, const std::string& plural = "");

}  // namespace dtes::report
