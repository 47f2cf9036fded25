/* Graphviz 2.42 alone, without RoboFlow Sim: two renders of one small graph,
 * through the documented libgvc calls only. With a gvContext per render
 * ("fresh") AddressSanitizer reports a heap-use-after-free in the second
 * gvLayout: the pango plugin compares against a font name that lived in the
 * first context's font dictionary, freed by gvFreeContext. With one context
 * for both renders ("shared") it reports nothing. docs/testing.md has the
 * stacks; src/authoring/dot.cc keeps one context for the process.
 *
 *   gcc -g -fsanitize=address tests/sanitize/graphviz_context_repro.c \
 *       $(pkg-config --cflags --libs libgvc) -o /tmp/gv_repro
 *   ASAN_OPTIONS=detect_leaks=0 /tmp/gv_repro fresh    # exit 1, the report
 *   ASAN_OPTIONS=detect_leaks=0 /tmp/gv_repro shared   # exit 0
 *
 * Not built by CMake: it checks the Debian library, not the project, e.g.
 * after a Graphviz upgrade. */
#include <graphviz/gvc.h>
#include <stdio.h>
#include <string.h>

static int render(GVC_t *context, const char *dot, const char *file) {
  Agraph_t *graph = agmemread(dot);
  if (graph == NULL) return 1;
  int failed = gvLayout(context, graph, "dot");
  if (failed == 0) {
    failed = gvRenderFilename(context, graph, "svg", file);
    gvFreeLayout(context, graph);
  }
  agclose(graph);
  return failed;
}

int main(int argc, char **argv) {
  if (argc != 2 || (strcmp(argv[1], "fresh") != 0 && strcmp(argv[1], "shared") != 0)) {
    fprintf(stderr, "usage: %s fresh|shared\n", argv[0]);
    return 2;
  }
  const int shared = strcmp(argv[1], "shared") == 0;
  const char *dot = "digraph { a -> b [label=x] }";
  GVC_t *one = shared ? gvContext() : NULL;
  for (int i = 0; i < 2; ++i) {
    GVC_t *context = shared ? one : gvContext();
    if (render(context, dot, "/dev/null") != 0) return 1;
    if (!shared) gvFreeContext(context);
  }
  if (shared) gvFreeContext(one);
  puts("two renders, no finding");
  return 0;
}
