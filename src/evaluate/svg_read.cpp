// Reading scribble's SVG output back into a Drawing, for `scribble evaluate`. A hand-written,
// non-recursive XML scanner for the subset scribble writes (elements, attributes, comments,
// processing instructions, CDATA, a DOCTYPE without expansion); no entity is expanded and
// nothing is allocated in proportion to anything but the file size, so hostile files
// (billion laughs, deep nesting, huge numbers, truncation) end in Error(path, "line N: ...").
#include "scribble/svg_read.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/output_file.hpp"
#include "evaluate/svg_syntax.hpp"
#include "scribble/error.hpp"
#include "scribble/limits.hpp"

namespace scribble {

namespace {

using detail::Affine;
using detail::SvgSyntaxError;

constexpr std::size_t kMaxBytes = limits::kSvgFileBytes;
constexpr std::size_t kMaxDepth = 256;
constexpr std::size_t kMaxAttributes = 256;

struct Attribute {
  std::string_view name;
  std::string_view value;
  std::size_t at = 0;  // offset of the value in the file
};

// Inherited presentation state of an element.
struct State {
  Affine ctm;
  double stroke_width = 1.0;  // SVG's initial value
  std::string_view stroke;    // "" = not given
  std::string_view fill;      // "" = not given (initial value black)
  bool skip = false;          // not rendered: hidden, or inside <defs> and the like
};

bool is_name_char(char c) {
  const unsigned char u = static_cast<unsigned char>(c);
  return u >= 0x80 || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
         c == '_' || c == ':' || c == '-' || c == '.';
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && detail::is_svg_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && detail::is_svg_space(s.back())) s.remove_suffix(1);
  return s;
}

// "<name>", shortened: for messages (built by append, which GCC 12's -Wrestrict accepts).
std::string tag(std::string_view name) {
  std::string s(1, '<');
  s.append(name.substr(0, 64));
  s.push_back('>');
  return s;
}

bool is_none(std::string_view paint) { return paint == "none" || paint == "transparent"; }

bool is_white(std::string_view paint) {
  std::string p;
  for (char c : paint.substr(0, 32)) {
    if (!detail::is_svg_space(c))
      p += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return p == "white" || p == "#fff" || p == "#ffffff" || p == "rgb(255,255,255)";
}

class SvgReader {
 public:
  SvgReader(std::string_view text, const std::string& name, bool by_colour)
      : text_(text), name_(name), by_colour_(by_colour) {}

  double mm_per_unit() const { return mm_per_unit_; }
  const std::optional<Placement>& placement() const { return placement_; }
  const std::optional<ToneSpace>& tone_space() const { return tone_space_; }
  void read() {
    try {
      scan();
    } catch (const SvgSyntaxError& e) {
      fail(e.offset, e.why);
    }
    if (!root_seen_) fail(text_.size(), "no <svg> element");
    if (!root_closed_) fail(text_.size(), "unexpected end of file inside <svg>");
  }
  // After read(): the frame (width, height), the drawing of one pen (moved out), or by colour
  // every ink's drawing, in the order first drawn (moved out).
  const Drawing& frame() const { return out_; }
  Drawing take_drawing() { return pens_.empty() ? out_ : std::move(pens_.front().ink.drawing); }
  std::vector<SvgInk> take_inks() {
    std::vector<SvgInk> out;
    for (Ink& k : pens_) out.push_back(std::move(k.ink));
    pens_.clear();
    return out;
  }

 private:
  [[noreturn]] void fail(std::size_t at, const std::string& why) const {
    at = std::min(at, text_.size());
    const auto line =
        1 + std::count(text_.begin(), text_.begin() + static_cast<std::ptrdiff_t>(at), '\n');
    throw Error(name_, "line " + std::to_string(line) + ": " + why);
  }

  // Offset of `needle` at or after pos_, or failure naming what was left open.
  std::size_t find(std::string_view needle, const char* what) const {
    const std::size_t k = text_.find(needle, pos_);
    if (k == std::string_view::npos) fail(pos_, std::string("unterminated ") + what);
    return k;
  }

  void scan() {
    if (text_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = 3;  // UTF-8 byte-order mark
    while (pos_ < text_.size() && !root_closed_) {
      const std::size_t lt = text_.find('<', pos_);
      const std::size_t text_end = lt == std::string_view::npos ? text_.size() : lt;
      if (!root_seen_ && !trim(text_.substr(pos_, text_end - pos_)).empty()) {
        fail(pos_, "not an SVG file (text before the root element)");
      }
      if (lt == std::string_view::npos) break;
      pos_ = lt;
      markup();
    }
  }

  void markup() {
    const std::string_view rest = text_.substr(pos_);
    if (rest.starts_with("<?")) {
      pos_ = find("?>", "processing instruction") + 2;
    } else if (rest.starts_with("<!--")) {
      pos_ += 4;
      pos_ = find("-->", "comment") + 3;
    } else if (rest.starts_with("<![CDATA[")) {
      pos_ = find("]]>", "CDATA section") + 3;
    } else if (rest.starts_with("<!")) {
      doctype();
    } else if (rest.starts_with("</")) {
      end_tag();
    } else {
      start_tag();
    }
  }

  // <!DOCTYPE ...>, with an internal subset in brackets skipped unread (no entity expansion).
  void doctype() {
    const std::size_t at = pos_;
    if (root_seen_) fail(at, "DOCTYPE inside the document");
    int brackets = 0;
    char quote = 0;
    for (pos_ += 2; pos_ < text_.size(); ++pos_) {
      const char c = text_[pos_];
      if (quote) {
        if (c == quote) quote = 0;
      } else if (c == '"' || c == '\'') {
        quote = c;
      } else if (c == '[') {
        ++brackets;
      } else if (c == ']') {
        --brackets;
      } else if (c == '>' && brackets <= 0) {
        ++pos_;
        return;
      }
    }
    fail(at, "unterminated DOCTYPE");
  }

  std::string_view read_name() {
    const std::size_t from = pos_;
    while (pos_ < text_.size() && is_name_char(text_[pos_])) ++pos_;
    if (pos_ == from) fail(from, "expected a name");
    return text_.substr(from, pos_ - from);
  }

  void skip_space() {
    while (pos_ < text_.size() && detail::is_svg_space(text_[pos_])) ++pos_;
  }

  void end_tag() {
    const std::size_t at = pos_;
    pos_ += 2;
    const std::string_view name = read_name();
    skip_space();
    if (pos_ >= text_.size() || text_[pos_] != '>') fail(pos_, "malformed end tag");
    ++pos_;
    if (open_.empty() || open_.back() != name) {
      std::string why = "end tag </";
      why.append(name.substr(0, 64));
      why.append("> does not close ");
      why.append(open_.empty() ? std::string("anything") : tag(open_.back()));
      fail(at, why);
    }
    open_.pop_back();
    states_.pop_back();
    if (open_.empty()) root_closed_ = true;
  }

  void start_tag() {
    const std::size_t at = pos_;
    ++pos_;
    const std::string_view name = read_name();
    attributes_.clear();
    bool self_closing = false;
    for (;;) {
      const std::size_t before = pos_;
      skip_space();
      if (pos_ >= text_.size()) fail(at, "unterminated tag " + tag(name));
      if (text_[pos_] == '>') {
        ++pos_;
        break;
      }
      if (text_.substr(pos_, 2) == "/>") {
        pos_ += 2;
        self_closing = true;
        break;
      }
      if (pos_ == before) fail(pos_, "expected a space between attributes");
      if (attributes_.size() >= kMaxAttributes) fail(pos_, "too many attributes");
      Attribute attr;
      attr.name = read_name();
      skip_space();
      if (pos_ >= text_.size() || text_[pos_] != '=')
        fail(pos_, "expected '=' after an attribute name");
      ++pos_;
      skip_space();
      if (pos_ >= text_.size() || (text_[pos_] != '"' && text_[pos_] != '\'')) {
        fail(pos_, "attribute value must be quoted");
      }
      const char quote = text_[pos_++];
      const std::size_t end = text_.find(quote, pos_);
      if (end == std::string_view::npos) fail(pos_, "unterminated attribute value");
      attr.value = text_.substr(pos_, end - pos_);
      attr.at = pos_;
      if (attr.value.find('<') != std::string_view::npos) fail(pos_, "'<' in an attribute value");
      pos_ = end + 1;
      attributes_.push_back(attr);
    }
    if (root_closed_) fail(at, "content after the root element");
    if (open_.size() >= kMaxDepth) fail(at, "elements nested too deeply");
    State state = states_.empty() ? State{} : states_.back();
    element(name, at, state);
    if (!self_closing) {
      open_.push_back(name);
      states_.push_back(state);
    } else if (open_.empty()) {
      root_closed_ = true;
    }
  }

  const Attribute* attribute(std::string_view name) const {
    for (const Attribute& a : attributes_) {
      if (a.name == name) return &a;
    }
    return nullptr;
  }

  // Runs `f` on the attribute's value, moving syntax errors to the attribute's position.
  template <typename F>
  auto with_value(const Attribute& attr, F f) const {
    try {
      return f(attr.value);
    } catch (const SvgSyntaxError& e) {
      fail(attr.at + std::min(e.offset, attr.value.size()),
           std::string(attr.name.substr(0, 32)) + ": " + e.why);
    }
  }

  double number_attribute(std::string_view name, double fallback) const {
    const Attribute* a = attribute(name);
    if (!a) return fallback;
    return with_value(*a, [](std::string_view v) { return detail::parse_length(v); });
  }

  void apply_property(std::string_view key, std::string_view value, std::size_t at,
                      State& state) const {
    value = trim(value);
    if (key == "stroke-width") {
      try {
        state.stroke_width = detail::parse_length(value);
      } catch (const SvgSyntaxError& e) {
        fail(at, "stroke-width: " + e.why);
      }
      if (state.stroke_width < 0.0) fail(at, "negative stroke-width");
    } else if (key == "stroke") {
      state.stroke = value;
    } else if (key == "fill") {
      state.fill = value;
    } else if ((key == "display" && value == "none") ||
               (key == "visibility" && (value == "hidden" || value == "collapse"))) {
      state.skip = true;
    }
  }

  void apply_presentation(State& state) const {
    for (const Attribute& a : attributes_) apply_property(a.name, a.value, a.at, state);
    if (const Attribute* style = attribute("style")) {  // style= overrides the attributes
      std::string_view rest = style->value;
      while (!rest.empty()) {
        const std::size_t semi = std::min(rest.find(';'), rest.size());
        const std::string_view decl = rest.substr(0, semi);
        rest.remove_prefix(std::min(semi + 1, rest.size()));
        const std::size_t colon = decl.find(':');
        if (colon == std::string_view::npos) continue;
        const std::size_t at =
            style->at + static_cast<std::size_t>(decl.data() - style->value.data());
        apply_property(trim(decl.substr(0, colon)), decl.substr(colon + 1), at, state);
      }
    }
    if (const Attribute* t = attribute("transform")) {
      const Affine m =
          with_value(*t, [](std::string_view v) { return detail::parse_transform(v); });
      state.ctm = state.ctm.then(m);
      if (!state.ctm.finite()) fail(t->at, "transform overflows");
    }
  }

  void root(std::size_t at) {
    double x0 = 0.0, y0 = 0.0, w = 0.0, h = 0.0;
    if (const Attribute* vb = attribute("viewBox")) {
      const std::vector<double> v =
          with_value(*vb, [](std::string_view s) { return detail::parse_number_list(s, 4); });
      if (v.size() != 4) fail(vb->at, "viewBox needs 4 numbers");
      x0 = v[0];
      y0 = v[1];
      w = v[2];
      h = v[3];
    } else {
      const Attribute* aw = attribute("width");
      const Attribute* ah = attribute("height");
      if (!aw || !ah) fail(at, "the <svg> element has no viewBox");
      auto plain = [&](const Attribute& a) {
        std::size_t i = 0;
        const std::string_view v = trim(a.value);
        const double d = with_value(a, [&](std::string_view) { return detail::read_number(v, i); });
        if (i != v.size() && v.substr(i) != "px")
          fail(a.at, "no viewBox, and width/height are not in pixels");
        return d;
      };
      w = plain(*aw);
      h = plain(*ah);
    }
    if (!(w > 0.0) || !(h > 0.0) || w > 1e9 || h > 1e9) {
      fail(at, "the frame (viewBox) must have a positive width and height up to 1e9");
    }
    out_.width = w;
    out_.height = h;
    // A width with a unit ("180mm", "7in", "680px": CSS pixels of 1/96 in) gives the scale; no
    // unit means none.
    if (const Attribute* aw = attribute("width")) {
      const std::string_view v = trim(aw->value);
      const bool physical =
          v.size() > 2 && (v.ends_with("mm") || v.ends_with("cm") || v.ends_with("in") ||
                           v.ends_with("pt") || v.ends_with("pc") || v.ends_with("px"));
      if (physical) {
        const double px =
            with_value(*aw, [](std::string_view t) { return detail::parse_length(t); });
        if (!(px > 0.0) || !std::isfinite(px)) fail(aw->at, "width must be a positive size");
        mm_per_unit_ = px * 25.4 / 96.0 / w;
      }
    }
    base_.e = -x0;
    base_.f = -y0;
    if (const Attribute* a = attribute("data-scribble-placement")) read_placement(*a);
    if (const Attribute* a = attribute("data-scribble-tone-space")) {
      try {
        tone_space_ = parse_tone_space(trim(a->value));
      } catch (const Error&) {
        fail(a->at, "data-scribble-tone-space must be pixel or linear");
      }
    }
  }

  // Where the drawing's source frame lies on the page (written by scribble for page plots).
  void read_placement(const Attribute& a) {
    const std::vector<double> v =
        with_value(a, [](std::string_view s) { return detail::parse_number_list(s, 6); });
    if (v.size() != 6) fail(a.at, "data-scribble-placement needs 6 numbers");
    Placement p;
    p.source_width = v[0];
    p.source_height = v[1];
    p.scale = v[2];
    p.x = v[3];
    p.y = v[4];
    p.rotate = static_cast<int>(v[5]);
    const bool sides = v[0] > 0 && v[1] > 0 && v[0] <= 1e9 && v[1] <= 1e9;
    const bool scale = v[2] > 0 && v[2] <= 1e9 && v[2] * std::max(v[0], v[1]) >= 1e-9;
    const bool offset = std::abs(v[3]) <= 1e9 && std::abs(v[4]) <= 1e9;
    const bool turn = v[5] == 0 || v[5] == 90 || v[5] == 180 || v[5] == 270;
    if (!sides || !scale || !offset || !turn) fail(a.at, "data-scribble-placement is out of range");
    // The placed frame must lie on the page (within rounding) and not vanish on it.
    const bool turned = p.rotate == 90 || p.rotate == 270;
    const double w = p.scale * (turned ? p.source_height : p.source_width);
    const double h = p.scale * (turned ? p.source_width : p.source_height);
    const double slack = 1e-3 * std::max(out_.width, out_.height);
    const bool inside = p.x >= -slack && p.y >= -slack && p.x + w <= out_.width + slack &&
                        p.y + h <= out_.height + slack;
    if (!inside || std::max(w / out_.width, h / out_.height) < 0.01) {
      fail(a.at, "data-scribble-placement puts the image outside the page, or makes it vanish");
    }
    placement_ = p;
  }

  void check_drawable(const State& state, std::size_t at) const {
    if (!state.ctm.is_similarity()) fail(at, "non-uniform or degenerate transform");
  }

  // One pen's drawing: all of them in one, or (by colour) one per paint.
  struct Ink {
    SvgInk ink;
    std::optional<double> line_width, dot_diameter;
  };
  Ink& ink_of(std::string_view paint) {
    std::string key;
    if (by_colour_) {
      for (char c : paint.substr(0, 64)) {
        if (!detail::is_svg_space(c))
          key += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      }
      if (key.empty()) key = "black";  // SVG's initial fill (and the ink of an unset stroke)
    }
    for (Ink& k : pens_) {
      if (k.ink.paint == key) return k;
    }
    if (pens_.size() >= kMaxInks) fail(pos_, "more than " + std::to_string(kMaxInks) + " colours");
    pens_.push_back({{key, out_}, std::nullopt, std::nullopt});
    return pens_.back();
  }

  void set_pen(std::optional<double>& pen, double value, const char* what, std::size_t at) {
    if (!std::isfinite(value)) fail(at, std::string(what) + " overflows");
    if (!pen) {
      pen = value;
    } else if (std::abs(*pen - value) > 1e-6 * std::max(*pen, value)) {
      char buf[96];
      std::snprintf(buf, sizeof buf, "s must be equal (found %g and %g)", *pen, value);
      fail(at, std::string("all ") + what + buf);
    }
  }

  void add_subpaths(std::vector<detail::Subpath>& subpaths, const State& state, std::size_t at) {
    if (subpaths.empty() || is_none(state.stroke) || state.stroke_width == 0.0) return;
    check_drawable(state, at);
    Ink& ink = ink_of(state.stroke);
    set_pen(ink.line_width, state.stroke_width * state.ctm.scale(), "stroke width", at);
    ink.ink.drawing.line_width = *ink.line_width;
    for (detail::Subpath& s : subpaths) {
      // Transformed in place and moved: a copy would double the peak memory of a long path.
      for (Point& p : s.points) {
        p = state.ctm.apply(p);
        if (!std::isfinite(p.x) || !std::isfinite(p.y)) fail(at, "coordinate overflows");
      }
      Polyline line;
      line.closed = s.closed;
      line.points = std::move(s.points);
      ink.ink.drawing.lines.push_back(std::move(line));
    }
  }

  void points_element(std::string_view name, std::size_t at, const State& state) {
    std::vector<detail::Subpath> subpaths;
    detail::Subpath s;
    if (name == "line") {
      s.points = {{number_attribute("x1", 0.0), number_attribute("y1", 0.0)},
                  {number_attribute("x2", 0.0), number_attribute("y2", 0.0)}};
    } else {
      const Attribute* a = attribute("points");
      if (!a) return;
      const std::vector<double> v = with_value(*a, [&](std::string_view text) {
        return detail::parse_number_list(text, 2 * budget_.vertices);
      });
      if (v.size() % 2 != 0) fail(a->at, "points: odd number of coordinates");
      for (std::size_t i = 0; i + 1 < v.size(); i += 2) {
        budget_.vertices -= 1;  // parse_number_list capped the count at twice the budget
        s.points.push_back({v[i], v[i + 1]});
      }
      s.closed = name == "polygon";
    }
    if (s.points.size() < 2) return;
    try {
      budget_.take_polyline(at);
    } catch (const SvgSyntaxError& e) {
      fail(at, e.why);
    }
    subpaths.push_back(std::move(s));
    add_subpaths(subpaths, state, at);
  }

  void element(std::string_view qname, std::size_t at, State& state) {
    std::string_view name = qname;
    if (name.starts_with("svg:")) name.remove_prefix(4);
    const bool is_root = !root_seen_;
    if (is_root) {
      if (name != "svg") fail(at, "the root element is " + tag(qname) + ", not <svg>");
      root_seen_ = true;
      root(at);
      state.ctm = base_;
    } else if (name == "svg") {
      fail(at, "nested <svg> elements are not supported");
    }
    apply_presentation(state);
    static constexpr std::string_view kHidden[] = {
        "defs",           "clipPath",       "mask",          "pattern",
        "marker",         "symbol",         "metadata",      "title",
        "desc",           "text",           "foreignObject", "script",
        "linearGradient", "radialGradient", "filter",        "sodipodi:namedview"};
    if (std::find(std::begin(kHidden), std::end(kHidden), name) != std::end(kHidden)) {
      state.skip = true;
    }
    if (state.skip) return;
    if (name == "path") {
      const Attribute* d = attribute("d");
      if (!d) return;
      std::vector<detail::Subpath> subpaths;
      with_value(*d, [&](std::string_view v) {
        detail::parse_path_data(v, subpaths, budget_);
        return 0;
      });
      add_subpaths(subpaths, state, at);
    } else if (name == "line" || name == "polyline" || name == "polygon") {
      points_element(name, at, state);
    } else if (name == "circle") {
      const double r = number_attribute("r", 0.0);
      if (r < 0.0) fail(at, "negative circle radius");
      if (r == 0.0 || is_none(state.fill)) return;
      check_drawable(state, at);
      Ink& ink = ink_of(state.fill);
      set_pen(ink.dot_diameter, 2.0 * r * state.ctm.scale(), "dot diameter", at);
      ink.ink.drawing.dot_diameter = *ink.dot_diameter;
      try {
        budget_.take_vertex(at);
      } catch (const SvgSyntaxError& e) {
        fail(at, e.why);
      }
      const Point c = state.ctm.apply({number_attribute("cx", 0.0), number_attribute("cy", 0.0)});
      if (!std::isfinite(c.x) || !std::isfinite(c.y)) fail(at, "coordinate overflows");
      ink.ink.drawing.dots.push_back(c);
    } else if (name == "rect") {
      // A page background is fine; ink in a rectangle cannot be represented.
      if (!(is_none(state.fill) || is_white(state.fill)) ||
          !(state.stroke.empty() || is_none(state.stroke) || is_white(state.stroke))) {
        fail(at, "filled or stroked <rect> elements are not supported");
      }
    } else if (name == "ellipse" || name == "use" || name == "image" || name == "style") {
      fail(at, tag(name) + " elements are not supported");
    }
  }

  std::string_view text_;
  const std::string& name_;
  std::size_t pos_ = 0;
  bool root_seen_ = false;
  bool root_closed_ = false;
  std::vector<std::string_view> open_;
  std::vector<State> states_;
  std::vector<Attribute> attributes_;
  Affine base_;
  detail::SvgBudget budget_;
  bool by_colour_;
  Drawing out_;  // the frame; drawables go to pens_
  std::vector<Ink> pens_;
  double mm_per_unit_ = 0.0;
  std::optional<Placement> placement_;
  std::optional<ToneSpace> tone_space_;
};

}  // namespace

namespace {

SvgFile parse(std::string_view text, const std::string& name, bool by_colour) {
  if (text.size() > kMaxBytes) throw Error(name, "SVG larger than 64 MiB");
  SvgReader reader(text, name, by_colour);
  SvgFile file;
  reader.read();
  file.mm_per_unit = reader.mm_per_unit();
  file.placement = reader.placement();
  file.tone_space = reader.tone_space();
  if (by_colour) {
    file.drawing = reader.frame();
    file.inks = reader.take_inks();
  } else {
    file.drawing = reader.take_drawing();
  }
  return file;
}

}  // namespace

SvgFile parse_svg_file(std::string_view text, const std::string& name) {
  return parse(text, name, false);
}

SvgFile parse_svg_inks(std::string_view text, const std::string& name) {
  return parse(text, name, true);
}

SvgFile read_svg_inks(const std::string& path) {
  return parse_svg_inks(detail::read_input(path, kMaxBytes, detail::Content::kText), path);
}

Drawing parse_svg_drawing(std::string_view text, const std::string& name) {
  return parse_svg_file(text, name).drawing;
}

Drawing source_drawing(const SvgFile& file) { return source_drawing(file, file.drawing); }

Drawing source_drawing(const SvgFile& file, const Drawing& drawing) {
  return file.placement ? unplace(drawing, *file.placement) : drawing;
}

Drawing read_svg_drawing(const std::string& path) { return read_svg_file(path).drawing; }

SvgFile read_svg_file(const std::string& path) {
  return parse_svg_file(detail::read_input(path, kMaxBytes, detail::Content::kText), path);
}

}  // namespace scribble
