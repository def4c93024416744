#pragma once
// A small scanner of the start and end tags of an XML document, for the load-time checks of
// SUMO's files (networks, demand and additional files, .sumocfg; src/sumo/sumo_inputs.h).
// It reports element names, attributes, the line of each tag and its depth; comments,
// processing instructions, <!DOCTYPE ...> and CDATA sections are skipped, text is ignored.
// It is not a validating parser: SUMO parses the files itself when it loads them, and
// reports what is malformed. A document that ends inside a tag, or before its root element
// is closed, is scanned up to there and reported as not complete.
//
// Why not std::regex: on SUMO's 5.4 MB DRT network this scan of every tag takes 7 ms (plus
// 1 ms to read the file), one std::regex pass for the <edge> ids alone 126 ms (measured,
// -O3; docs/networks.md, "Load-time checks").
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace teleopsim::sumo {

struct XmlAttribute {
  std::string_view name;
  std::string_view raw_value;  // as written, entities not decoded
};

struct XmlTag {
  std::string_view name;
  std::vector<XmlAttribute> attributes;
  std::size_t line = 0;  // 1-based line of the tag's '<'
  int depth = 0;         // 0: the root element
  bool self_closing = false;
  // The attribute's value with the predefined entities (&amp; &lt; &gt; &quot; &apos;) and
  // character references (&#N; &#xN;) decoded; nullopt if the tag has no such attribute.
  std::optional<std::string> Get(std::string_view attribute) const;
};

struct XmlScanResult {
  std::string root;       // the root element's name ("" if there is none)
  bool complete = false;  // the root element was closed and no tag was cut off
};

// Calls on_start for every start tag (also self-closing ones) and on_end (if set) for every
// end tag and after every self-closing tag, in document order. The views in XmlTag point
// into `text` and are valid during the call only.
XmlScanResult ScanXml(std::string_view text, const std::function<void(const XmlTag&)>& on_start,
                      const std::function<void(std::string_view name, int depth)>& on_end = {});

// The whole file as a string; nullopt if it cannot be opened.
std::optional<std::string> ReadTextFile(const std::string& path);

// Decodes the predefined entities and character references in `raw` (see XmlTag::Get).
std::string DecodeXmlText(std::string_view raw);

}  // namespace teleopsim::sumo
