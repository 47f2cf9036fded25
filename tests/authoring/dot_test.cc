#include "roboflow/authoring/dot.h"

#include <memory>

#include <gmock/gmock.h>
#include <graphviz/cgraph.h>
#include <gtest/gtest.h>

#include "../interpreter/program_builder.h"
#include "roboflow/core/files.h"
#include "roboflow/test_support/temp_dir.h"

namespace roboflow::authoring {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

// The DOT text read back by Graphviz, to check its structure attribute by
// attribute instead of by string matching.
class ParsedDot {
 public:
  explicit ParsedDot(const std::string& text) : graph_(agmemread(text.c_str()), &agclose) {}
  bool ok() const { return graph_ != nullptr; }
  Agraph_t* graph() const { return graph_.get(); }

  Agnode_t* Node(const std::string& id) const {
    return agnode(graph_.get(), const_cast<char*>(id.c_str()), 0);
  }
  std::string NodeAttr(const std::string& id, const char* attribute) const {
    Agnode_t* node = Node(id);
    if (node == nullptr) return "<no node " + id + ">";
    char* value = agget(node, const_cast<char*>(attribute));
    return value == nullptr ? "" : value;
  }
  // The attribute of the edge tail -> head with the given label (or any).
  std::string EdgeAttr(const std::string& tail, const std::string& head, const std::string& label,
                       const char* attribute) const {
    Agnode_t* from = Node(tail);
    Agnode_t* to = Node(head);
    if (from == nullptr || to == nullptr) return "<no edge " + tail + " -> " + head + ">";
    for (Agedge_t* edge = agfstout(graph_.get(), from); edge != nullptr;
         edge = agnxtout(graph_.get(), edge)) {
      if (aghead(edge) != to) continue;
      const char* edge_label = agget(edge, const_cast<char*>("label"));
      if (!label.empty() && (edge_label == nullptr || label != edge_label)) continue;
      const char* value = agget(edge, const_cast<char*>(attribute));
      return value == nullptr ? "" : value;
    }
    return "<no edge " + tail + " -> " + head + " labelled " + label + ">";
  }
  // The names of the clusters, in order.
  std::vector<std::string> Clusters() const {
    std::vector<std::string> names;
    for (Agraph_t* sub = agfstsubg(graph_.get()); sub != nullptr; sub = agnxtsubg(sub))
      names.push_back(agnameof(sub));
    return names;
  }
  // The cluster a node is drawn in.
  std::string ClusterOf(const std::string& id) const {
    for (Agraph_t* sub = agfstsubg(graph_.get()); sub != nullptr; sub = agnxtsubg(sub)) {
      if (agnode(sub, const_cast<char*>(id.c_str()), 0) != nullptr) return agnameof(sub);
    }
    return "";
  }

 private:
  std::unique_ptr<Agraph_t, decltype(&agclose)> graph_;
};

lang::Program WithCall() {
  return testing::MakeProgram({
      testing::MakeGraph(
          "main", "look",
          {testing::LookAt("look", 0.0, 0.9, "fetch"), testing::Call("fetch", "grab", "done", "stuck"),
           testing::SuccessNode("done"), testing::FailureNode("stuck")}),
      testing::MakeGraph("grab", "go",
                         {testing::Navigate("go", "table", "pick", "lost"),
                          testing::Manipulate("pick", "block_to_box", "got", "lost", "lost", "lost"),
                          testing::SuccessNode("got"), testing::FailureNode("lost")}),
  });
}

TEST(DotTest, ShapesColoursAndClusters) {
  const std::string dot = ProgramToDot(testing::PaperLoop());
  const ParsedDot parsed(dot);
  ASSERT_TRUE(parsed.ok()) << dot;
  EXPECT_EQ(std::string(agnameof(parsed.graph())), "blocks_in_box");
  EXPECT_TRUE(agisdirected(parsed.graph()));
  EXPECT_EQ(parsed.Clusters(), std::vector<std::string>{"cluster_main"});
  EXPECT_EQ(agnnodes(parsed.graph()), 5);  // start + 4 nodes
  EXPECT_EQ(agnedges(parsed.graph()), 6);  // start edge + 1 + 4 outputs

  EXPECT_EQ(parsed.NodeAttr("main@start", "shape"), "circle");
  EXPECT_EQ(parsed.NodeAttr("main@start", "label"), "start");
  EXPECT_EQ(parsed.NodeAttr("main/look_down", "shape"), "box");
  EXPECT_EQ(parsed.NodeAttr("main/look_down", "label"), "look_down\\nlook_at\\npan 0  tilt 0.9");
  EXPECT_EQ(parsed.NodeAttr("main/put_block", "label"), "put_block\\nmanipulate\\naction block_to_box");
  EXPECT_EQ(parsed.NodeAttr("main/done", "shape"), "doublecircle");
  EXPECT_EQ(parsed.NodeAttr("main/done", "fillcolor"), "palegreen");
  EXPECT_EQ(parsed.NodeAttr("main/stuck", "shape"), "doubleoctagon");
  EXPECT_EQ(parsed.NodeAttr("main/stuck", "fillcolor"), "lightcoral");
  EXPECT_EQ(parsed.NodeAttr("main/stuck", "color"), "red3");
  EXPECT_EQ(parsed.ClusterOf("main/put_block"), "cluster_main");

  EXPECT_EQ(parsed.EdgeAttr("main@start", "main/look_down", "", "color"), "gray20");
  EXPECT_EQ(parsed.EdgeAttr("main/put_block", "main/look_down", "success", "style"), "");
  EXPECT_EQ(parsed.EdgeAttr("main/put_block", "main/done", "", "label"), "not_found");
  EXPECT_EQ(parsed.EdgeAttr("main/put_block", "main/stuck", "unreachable", "label"), "unreachable");
  EXPECT_EQ(parsed.EdgeAttr("main/put_block", "main/stuck", "failure", "label"), "failure");
}

TEST(DotTest, CallsLinkToTheCalleeCluster) {
  const std::string dot = ProgramToDot(WithCall());
  const ParsedDot parsed(dot);
  ASSERT_TRUE(parsed.ok()) << dot;
  EXPECT_EQ(parsed.Clusters(), (std::vector<std::string>{"cluster_main", "cluster_grab"}));
  EXPECT_EQ(parsed.ClusterOf("grab@start"), "cluster_grab");
  EXPECT_EQ(parsed.ClusterOf("grab/pick"), "cluster_grab");
  EXPECT_EQ(parsed.NodeAttr("main/fetch", "peripheries"), "2");
  EXPECT_EQ(parsed.NodeAttr("main/fetch", "label"), "fetch\\ncall\\ngrab");
  EXPECT_EQ(parsed.NodeAttr("grab/go", "label"), "go\\nnavigate\\nto table");
  EXPECT_EQ(parsed.EdgeAttr("main/fetch", "grab@start", "calls", "style"), "dashed");
  EXPECT_EQ(parsed.EdgeAttr("main/fetch", "grab@start", "calls", "color"), "darkorange");
  EXPECT_EQ(parsed.EdgeAttr("main/fetch", "main/done", "success", "style"), "");
  EXPECT_EQ(parsed.EdgeAttr("main/fetch", "main/stuck", "failure", "label"), "failure");
  Agraph_t* main_cluster = agsubg(parsed.graph(), const_cast<char*>("cluster_main"), 0);
  ASSERT_NE(main_cluster, nullptr);
  EXPECT_EQ(std::string(agget(main_cluster, const_cast<char*>("label"))), "main (main)");
}

TEST(DotTest, EdgeCoverageMarksNeverTakenEdges) {
  DotOptions options;
  options.edge_counts = std::map<std::string, int>{{"main/look_down.done", 4},
                                                   {"main/put_block.success", 3},
                                                   {"main/put_block.not_found", 1},
                                                   {"main/put_block.failure", 0}};
  const std::string dot = ProgramToDot(testing::PaperLoop(), options);
  const ParsedDot parsed(dot);
  ASSERT_TRUE(parsed.ok()) << dot;
  EXPECT_EQ(parsed.EdgeAttr("main/look_down", "main/put_block", "", "label"), "done (4)");
  EXPECT_EQ(parsed.EdgeAttr("main/look_down", "main/put_block", "", "color"), "royalblue3");
  EXPECT_EQ(parsed.EdgeAttr("main/look_down", "main/put_block", "", "penwidth"), "3.32");
  EXPECT_EQ(parsed.EdgeAttr("main/put_block", "main/look_down", "success (3)", "penwidth"), "3.00");
  EXPECT_EQ(parsed.EdgeAttr("main/put_block", "main/done", "not_found (1)", "style"), "");
  EXPECT_EQ(parsed.EdgeAttr("main/put_block", "main/stuck", "unreachable (0)", "style"), "dashed");
  EXPECT_EQ(parsed.EdgeAttr("main/put_block", "main/stuck", "unreachable (0)", "color"), "gray60");
  EXPECT_EQ(parsed.EdgeAttr("main/put_block", "main/stuck", "failure (0)", "style"), "dashed");
}

TEST(DotTest, NamesAreQuotedSafely) {
  lang::Program program = WithCall();
  program.name = "say \"hi\"\\";
  std::get<lang::NavigateParams>(program.graphs[1].nodes[0].params).location = "room \"B\"";
  const std::string dot = ProgramToDot(program);
  const ParsedDot parsed(dot);
  ASSERT_TRUE(parsed.ok()) << dot;
  // DOT keeps backslashes in IDs; a label shows "\\\\" as one.
  EXPECT_EQ(std::string(agnameof(parsed.graph())), "say \"hi\"\\\\");
  EXPECT_EQ(parsed.NodeAttr("grab/go", "label"), "go\\nnavigate\\nto room \"B\"");
}

TEST(DotTest, FormatFromExtension) {
  EXPECT_EQ(DotFormatOf("a/b.svg"), DotFormat::kSvg);
  EXPECT_EQ(DotFormatOf("b.png"), DotFormat::kPng);
  EXPECT_EQ(DotFormatOf("b.dot"), DotFormat::kDot);
  EXPECT_EQ(DotFormatOf("b.gv"), DotFormat::kDot);
  EXPECT_EQ(DotFormatOf("b.pdf"), std::nullopt);
  EXPECT_EQ(DotFormatOf("svg"), std::nullopt);
}

TEST(DotTest, RendersSvgAndPng) {
  test_support::TempDir dir;
  const std::string dot = ProgramToDot(WithCall());
  const RenderStatus svg = RenderDot(dot, dir / "p.svg", DotFormat::kSvg);
  ASSERT_TRUE(svg.ok()) << svg.error;
  const std::string text = core::ReadExistingFile(dir / "p.svg");
  EXPECT_THAT(text, StartsWith("<?xml"));
  EXPECT_THAT(text, HasSubstr("<svg"));
  EXPECT_THAT(text, HasSubstr("</svg>"));
  EXPECT_THAT(text, HasSubstr("class=\"cluster\""));
  EXPECT_THAT(text,
              HasSubstr(">action block_to_box<"));  // the pick box
  // Every graph node and edge is drawn.
  size_t nodes = 0;
  for (size_t at = text.find("class=\"node\""); at != std::string::npos;
       at = text.find("class=\"node\"", at + 1)) {
    ++nodes;
  }
  EXPECT_EQ(nodes, 10u);

  const RenderStatus png = RenderDot(dot, dir / "p.png", DotFormat::kPng);
  ASSERT_TRUE(png.ok()) << png.error;
  EXPECT_THAT(core::ReadExistingFile(dir / "p.png"), StartsWith("\x89PNG\r\n\x1a\n"));

  const RenderStatus text_file = RenderDot(dot, dir / "p.dot", DotFormat::kDot);
  ASSERT_TRUE(text_file.ok()) << text_file.error;
  EXPECT_EQ(core::ReadExistingFile(dir / "p.dot"), dot);
}

TEST(DotTest, RenderErrorsAreReported) {
  test_support::TempDir dir;
  const RenderStatus bad = RenderDot("digraph { a -> }", dir / "bad.svg", DotFormat::kSvg);
  EXPECT_THAT(bad.error, HasSubstr("Graphviz cannot read the DOT text: syntax error in line 1"));
  EXPECT_FALSE(std::filesystem::exists(dir / "bad.svg"));

  const RenderStatus unwritable = RenderDot("digraph { a -> b }", dir / "missing/x.svg", DotFormat::kSvg);
  EXPECT_THAT(unwritable.error,
              HasSubstr("Graphviz cannot render " + (dir / "missing/x.svg").string() + " as svg"));
  const RenderStatus unwritable_dot = RenderDot("digraph { a -> b }", dir / "missing/x.dot", DotFormat::kDot);
  EXPECT_EQ(unwritable_dot.error, "cannot write " + (dir / "missing/x.dot").string());
}

}  // namespace
}  // namespace roboflow::authoring
