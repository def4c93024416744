#include "src/sumo/xml_scan.h"

#include <algorithm>
#include <cstdint>
#include <fstream>

namespace teleopsim::sumo {
namespace {

bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

void AppendUtf8(std::uint32_t cp, std::string& out) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x110000) {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

// Walks `text` keeping the line number of the position.
class Cursor {
 public:
  explicit Cursor(std::string_view text) : text_(text) {}
  std::size_t pos() const { return pos_; }
  std::size_t line() const { return line_; }
  bool AtEnd() const { return pos_ >= text_.size(); }
  char Peek() const { return text_[pos_]; }
  bool StartsWith(std::string_view s) const { return text_.substr(pos_, s.size()) == s; }
  // Moves to `to` (<= size), counting the newlines passed.
  void AdvanceTo(std::size_t to) {
    to = std::min(to, text_.size());
    line_ += static_cast<std::size_t>(std::count(text_.data() + pos_, text_.data() + to, '\n'));
    pos_ = to;
  }
  void Advance(std::size_t n) { AdvanceTo(pos_ + n); }
  // Moves past the next occurrence of `s`; false (at the end) if there is none.
  bool SkipPast(std::string_view s) {
    const std::size_t e = text_.find(s, pos_);
    if (e == std::string_view::npos) {
      AdvanceTo(text_.size());
      return false;
    }
    AdvanceTo(e + s.size());
    return true;
  }
  void SkipSpace() {
    while (!AtEnd() && IsSpace(Peek())) {
      if (Peek() == '\n') ++line_;
      ++pos_;
    }
  }
  // A name: everything up to whitespace, '/', '>', '=' or the end.
  std::string_view Name() {
    const std::size_t b = pos_;
    while (!AtEnd()) {
      const char c = Peek();
      if (IsSpace(c) || c == '/' || c == '>' || c == '=') break;
      ++pos_;
    }
    return text_.substr(b, pos_ - b);
  }
  std::string_view Slice(std::size_t b, std::size_t e) const { return text_.substr(b, e - b); }

 private:
  std::string_view text_;
  std::size_t pos_ = 0, line_ = 1;
};

}  // namespace

std::string DecodeXmlText(std::string_view raw) {
  if (raw.find('&') == std::string_view::npos) return std::string(raw);
  std::string out;
  out.reserve(raw.size());
  for (std::size_t i = 0; i < raw.size(); ++i) {
    if (raw[i] != '&') {
      out += raw[i];
      continue;
    }
    const std::size_t semi = raw.find(';', i + 1);
    if (semi == std::string_view::npos) {
      out += raw[i];
      continue;
    }
    const std::string_view ent = raw.substr(i + 1, semi - i - 1);
    bool known = true;
    if (ent == "amp") {
      out += '&';
    } else if (ent == "lt") {
      out += '<';
    } else if (ent == "gt") {
      out += '>';
    } else if (ent == "quot") {
      out += '"';
    } else if (ent == "apos") {
      out += '\'';
    } else if (ent.size() >= 2 && ent[0] == '#') {
      const bool hex = ent[1] == 'x' || ent[1] == 'X';
      std::uint32_t cp = 0;
      const std::string_view digits = ent.substr(hex ? 2 : 1);
      known = !digits.empty() && digits.size() <= 8;
      for (char c : digits) {
        int d = -1;
        if (c >= '0' && c <= '9') d = c - '0';
        if (hex && c >= 'a' && c <= 'f') d = c - 'a' + 10;
        if (hex && c >= 'A' && c <= 'F') d = c - 'A' + 10;
        if (d < 0) known = false;
        cp = cp * (hex ? 16 : 10) + static_cast<std::uint32_t>(std::max(d, 0));
      }
      if (known) AppendUtf8(cp, out);
    } else {
      known = false;
    }
    if (known) {
      i = semi;
    } else {
      out += raw[i];
    }
  }
  return out;
}

std::optional<std::string> XmlTag::Get(std::string_view attribute) const {
  for (const auto& a : attributes)
    if (a.name == attribute) return DecodeXmlText(a.raw_value);
  return std::nullopt;
}

XmlScanResult ScanXml(std::string_view text, const std::function<void(const XmlTag&)>& on_start,
                      const std::function<void(std::string_view, int)>& on_end) {
  XmlScanResult result;
  Cursor c(text);
  XmlTag tag;
  int depth = 0;  // open elements
  bool root_closed = false;
  while (true) {
    const std::size_t lt = text.find('<', c.pos());
    if (lt == std::string_view::npos) break;
    c.AdvanceTo(lt);
    if (c.StartsWith("<!--")) {
      if (!c.SkipPast("-->")) return result;
      continue;
    }
    if (c.StartsWith("<![CDATA[")) {
      if (!c.SkipPast("]]>")) return result;
      continue;
    }
    if (c.StartsWith("<?")) {
      if (!c.SkipPast("?>")) return result;
      continue;
    }
    if (c.StartsWith("<!")) {  // <!DOCTYPE ...>, with an internal subset in [...]
      const std::size_t bracket = text.find('[', c.pos()), gt = text.find('>', c.pos());
      if (bracket != std::string_view::npos && bracket < gt) {
        c.AdvanceTo(bracket);
        if (!c.SkipPast("]")) return result;
      }
      if (!c.SkipPast(">")) return result;
      continue;
    }
    if (c.StartsWith("</")) {
      c.Advance(2);
      const std::string_view name = c.Name();
      if (!c.SkipPast(">")) return result;
      if (depth > 0) --depth;
      if (on_end) on_end(name, depth);
      if (depth == 0 && !result.root.empty()) root_closed = true;
      continue;
    }
    // A start tag.
    tag.line = c.line();
    c.Advance(1);
    tag.name = c.Name();
    tag.attributes.clear();
    tag.self_closing = false;
    tag.depth = depth;
    bool closed = false;
    while (true) {
      c.SkipSpace();
      if (c.AtEnd()) return result;
      const char ch = c.Peek();
      if (ch == '>') {
        c.Advance(1);
        closed = true;
        break;
      }
      if (ch == '/') {
        c.Advance(1);
        if (!c.AtEnd() && c.Peek() == '>') {
          c.Advance(1);
          tag.self_closing = true;
          closed = true;
          break;
        }
        continue;
      }
      const std::string_view name = c.Name();
      if (name.empty()) {  // a stray '=': skip it
        c.Advance(1);
        continue;
      }
      c.SkipSpace();
      if (c.AtEnd()) return result;
      if (c.Peek() != '=') {  // an attribute without a value (not XML): keep it empty
        tag.attributes.push_back({name, {}});
        continue;
      }
      c.Advance(1);
      c.SkipSpace();
      if (c.AtEnd()) return result;
      const char quote = c.Peek();
      if (quote != '"' && quote != '\'') {  // unquoted (not XML): up to whitespace or '>'
        const std::size_t b = c.pos();
        const std::string_view v = c.Name();
        tag.attributes.push_back({name, c.Slice(b, b + v.size())});
        continue;
      }
      c.Advance(1);
      const std::size_t b = c.pos();
      const std::size_t e = text.find(quote, b);
      if (e == std::string_view::npos) return result;
      tag.attributes.push_back({name, c.Slice(b, e)});
      c.AdvanceTo(e + 1);
    }
    if (!closed) return result;
    if (depth == 0) {
      if (!result.root.empty()) root_closed = false;  // a second root element: not well-formed
      if (result.root.empty()) result.root = std::string(tag.name);
    }
    if (on_start) on_start(tag);
    if (tag.self_closing) {
      if (on_end) on_end(tag.name, depth);
      if (depth == 0) root_closed = true;
    } else {
      ++depth;
    }
  }
  result.complete = root_closed && depth == 0;
  return result;
}

std::optional<std::string> ReadTextFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return std::nullopt;
  const std::streamoff size = in.tellg();
  if (size < 0) return std::nullopt;
  std::string text(static_cast<std::size_t>(size), '\0');
  in.seekg(0);
  if (!in.read(text.data(), size)) return std::nullopt;
  return text;
}

}  // namespace teleopsim::sumo
