#pragma once

// Structural equality of two programs for round-trip tests: names, graphs,
// nodes, parameters and edges; locations are ignored (a rewritten file has
// its own).

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "roboflow/lang/program.h"

namespace roboflow::testing {

inline void ExpectSameParams(const lang::Node& a, const lang::Node& b, const std::string& where) {
  ASSERT_EQ(a.params.index(), b.params.index()) << where;
  if (const auto* pa = std::get_if<lang::LookAtParams>(&a.params)) {
    const auto& pb = std::get<lang::LookAtParams>(b.params);
    EXPECT_EQ(pa->pan, pb.pan) << where;
    EXPECT_EQ(pa->tilt, pb.tilt) << where;
  } else if (const auto* na = std::get_if<lang::NavigateParams>(&a.params)) {
    const auto& nb = std::get<lang::NavigateParams>(b.params);
    EXPECT_EQ(na->location, nb.location) << where;
    EXPECT_EQ(na->pose, nb.pose) << where;
    EXPECT_EQ(na->by, nb.by) << where;
  } else if (const auto* ma = std::get_if<lang::ManipulateParams>(&a.params)) {
    const auto& mb = std::get<lang::ManipulateParams>(b.params);
    EXPECT_EQ(ma->action, mb.action) << where;
    EXPECT_EQ(ma->similarity, mb.similarity) << where;
    EXPECT_EQ(std::filesystem::absolute(ma->action_file).lexically_normal(),
              std::filesystem::absolute(mb.action_file).lexically_normal())
        << where;
  } else if (const auto* ca = std::get_if<lang::CallParams>(&a.params)) {
    const auto& cb = std::get<lang::CallParams>(b.params);
    EXPECT_EQ(ca->target, cb.target) << where;
    EXPECT_EQ(ca->graph, cb.graph) << where;
  }
}

inline void ExpectSameGraph(const lang::Graph& a, const lang::Graph& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.local_name, b.local_name) << a.name;
  EXPECT_EQ(a.start, b.start) << a.name;
  ASSERT_EQ(a.nodes.size(), b.nodes.size()) << a.name;
  for (size_t i = 0; i < a.nodes.size(); ++i) {
    const lang::Node& na = a.nodes[i];
    const lang::Node& nb = b.nodes[i];
    const std::string where = a.name + "/" + na.name;
    EXPECT_EQ(na.name, nb.name) << where;
    EXPECT_EQ(na.kind, nb.kind) << where;
    ExpectSameParams(na, nb, where);
    ASSERT_EQ(na.edges.size(), nb.edges.size()) << where;
    for (size_t e = 0; e < na.edges.size(); ++e) {
      EXPECT_EQ(na.edges[e].output, nb.edges[e].output) << where;
      EXPECT_EQ(na.edges[e].target, nb.edges[e].target) << where << "." << na.edges[e].output;
    }
  }
}

// Every graph of `expected` is in `actual` with the same content, and the
// programs have the same name, description and main graph. With
// `same_graph_set`, `actual` has no other graphs either.
inline void ExpectSamePrograms(const lang::Program& expected, const lang::Program& actual,
                               bool same_graph_set = true) {
  EXPECT_EQ(expected.name, actual.name);
  EXPECT_EQ(expected.description, actual.description);
  EXPECT_EQ(expected.main_graph, actual.main_graph);
  if (same_graph_set) {
    EXPECT_EQ(expected.graphs.size(), actual.graphs.size());
  }
  for (const lang::Graph& graph : expected.graphs) {
    const lang::Graph* other = actual.FindGraph(graph.name);
    ASSERT_NE(other, nullptr) << "graph " << graph.name << " is missing";
    ExpectSameGraph(graph, *other);
  }
}

}  // namespace roboflow::testing
