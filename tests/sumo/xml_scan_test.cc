// The XML tag scanner of the load-time checks (src/sumo/xml_scan.h): what it reports on small
// documents with every construct it must skip, and on SUMO's shipped 5.4 MB DRT network, whose
// edge count is checked against an independent count (Python's xml.etree, below).
#include "src/sumo/xml_scan.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <unordered_set>
#include <vector>

namespace teleopsim::sumo {
namespace {

struct Seen {
  std::string name;
  std::size_t line;
  int depth;
  bool self_closing;
};

std::vector<Seen> Tags(const std::string& text, XmlScanResult* result = nullptr) {
  std::vector<Seen> out;
  const XmlScanResult r = ScanXml(text, [&](const XmlTag& t) {
    out.push_back({std::string(t.name), t.line, t.depth, t.self_closing});
  });
  if (result) *result = r;
  return out;
}

TEST(XmlScan, ElementsLinesAndDepths) {
  XmlScanResult r;
  const auto tags = Tags(
      "<?xml version=\"1.0\"?>\n"
      "<!-- <notatag a=\"1\"/> -->\n"
      "<routes>\n"
      "  <vType id=\"car\"/>\n"
      "  <vehicle id=\"v0\" depart=\"0\">\n"
      "    <route edges=\"a b\"/>\n"
      "  </vehicle>\n"
      "</routes>\n",
      &r);
  ASSERT_EQ(tags.size(), 4u);
  EXPECT_EQ(tags[0].name, "routes");
  EXPECT_EQ(tags[0].line, 3u);
  EXPECT_EQ(tags[0].depth, 0);
  EXPECT_EQ(tags[1].name, "vType");
  EXPECT_EQ(tags[1].line, 4u);
  EXPECT_EQ(tags[1].depth, 1);
  EXPECT_TRUE(tags[1].self_closing);
  EXPECT_EQ(tags[2].name, "vehicle");
  EXPECT_FALSE(tags[2].self_closing);
  EXPECT_EQ(tags[3].name, "route");
  EXPECT_EQ(tags[3].line, 6u);
  EXPECT_EQ(tags[3].depth, 2);
  EXPECT_EQ(r.root, "routes");
  EXPECT_TRUE(r.complete);
}

TEST(XmlScan, SkipsDoctypeCdataAndProcessingInstructions) {
  XmlScanResult r;
  const auto tags = Tags(
      "<!DOCTYPE net [ <!ENTITY x \"<edge id='fake'/>\"> ]>\n"
      "<net><![CDATA[ <edge id=\"fake2\"/> ]]><?pi <edge?><edge id=\"e\"/></net>",
      &r);
  ASSERT_EQ(tags.size(), 2u);
  EXPECT_EQ(tags[0].name, "net");
  EXPECT_EQ(tags[1].name, "edge");
  EXPECT_EQ(tags[1].line, 2u);
  EXPECT_TRUE(r.complete);
}

TEST(XmlScan, AttributesDecodedWithQuotesAndNewlines) {
  std::vector<std::string> got;
  ScanXml("<a x = 'it&apos;s &amp; &lt;b&gt;' y=\"&#65;&#x42;\" z=\"multi\nline\" w=\"\"/>",
          [&](const XmlTag& t) {
            for (const char* k : {"x", "y", "z", "w"}) got.push_back(t.Get(k).value_or("<none>"));
            got.push_back(t.Get("missing").value_or("<none>"));
          });
  ASSERT_EQ(got.size(), 5u);
  EXPECT_EQ(got[0], "it's & <b>");
  EXPECT_EQ(got[1], "AB");
  EXPECT_EQ(got[2], "multi\nline");
  EXPECT_EQ(got[3], "");
  EXPECT_EQ(got[4], "<none>");
  EXPECT_EQ(DecodeXmlText("a &unknown; &amp b"), "a &unknown; &amp b");  // left as written
}

TEST(XmlScan, EndTagsPairWithStartTags) {
  std::vector<std::string> events;
  const auto start = [&](const XmlTag& t) { events.push_back(std::string(1, '+').append(t.name)); };
  const auto end = [&](std::string_view name, int depth) {
    events.push_back(std::string(1, '-').append(name).append(std::to_string(depth)));
  };
  ScanXml("<r><a/><b><c></c></b></r>", start, end);
  const std::vector<std::string> want = {"+r", "+a", "-a1", "+b", "+c", "-c2", "-b1", "-r0"};
  EXPECT_EQ(events, want);
}

TEST(XmlScan, TruncatedDocumentsAreNotComplete) {
  for (const std::string text : {"<net><edge id=\"a\"/>", "<net><edge id=\"a", "<net><edge id=\"a\"/></net",
                                 "<net><!-- open comment", ""}) {
    XmlScanResult r;
    Tags(text, &r);
    EXPECT_FALSE(r.complete) << text;
  }
  XmlScanResult r;
  const auto tags = Tags("<net><edge id=\"a\"/><edge id=\"b", &r);
  EXPECT_EQ(tags.size(), 2u);  // up to the cut
  EXPECT_EQ(r.root, "net");
}

// SUMO's shipped OSM import of Berlin-Adlershof. Expected: 3641 non-internal edges, counted by
// Python's xml.etree.ElementTree (`len({e.get('id') for e in root.findall('edge') if
// e.get('function') != 'internal'})`) and by `grep '<edge ' | grep -vc 'function="internal"'`;
// exact, since both count the same elements. The time is printed for docs/networks.md
// ("Load-time checks"), not asserted: it depends on the machine.
TEST(XmlScan, ShippedDrtNetworkEdges) {
  const std::string path = std::string(TELEOPSIM_SUMO_HOME) + "/tools/game/DRT/osm.net.xml";
  const auto t0 = std::chrono::steady_clock::now();
  const auto text = ReadTextFile(path);
  ASSERT_TRUE(text) << path;
  const auto t1 = std::chrono::steady_clock::now();
  std::unordered_set<std::string> edges;
  std::size_t tags = 0;
  const XmlScanResult r = ScanXml(*text, [&](const XmlTag& t) {
    ++tags;
    if (t.depth == 1 && t.name == "edge" && t.Get("function").value_or("") != "internal")
      edges.insert(t.Get("id").value_or(""));
  });
  const auto t2 = std::chrono::steady_clock::now();
  EXPECT_EQ(r.root, "net");
  EXPECT_TRUE(r.complete);
  EXPECT_EQ(edges.size(), 3641u);
  std::printf("DRT/osm.net.xml: %.1f MB, %zu tags, read %.1f ms, scan %.1f ms\n", text->size() / 1e6, tags,
              std::chrono::duration<double, std::milli>(t1 - t0).count(),
              std::chrono::duration<double, std::milli>(t2 - t1).count());
}

}  // namespace
}  // namespace teleopsim::sumo
