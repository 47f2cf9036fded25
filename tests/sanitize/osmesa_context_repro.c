/* Mesa's OSMesa alone, without RoboFlow Sim: one context, made current on a
 * 16 x 16 buffer, as src/render/gl_context.cc does, kept to the process's
 * exit ("kept") or destroyed first ("destroy"). LeakSanitizer reports
 * allocations made inside libOSMesa.so.8 either way: 320 bytes in 3
 * allocations kept (the same two library offsets as in every sanitized
 * test that renders), 480 bytes in 5 destroyed (Debian bookworm's Mesa
 * 22.3.6, measured 2026-12-25). So tests/sanitize/lsan.supp suppresses
 * leaks allocated in libOSMesa.so, and the project keeps its one context
 * for the process (docs/testing.md).
 *
 *   gcc -g -fsanitize=address tests/sanitize/osmesa_context_repro.c -lOSMesa -o /tmp/osmesa_repro
 *   LP_NUM_THREADS=1 /tmp/osmesa_repro           # "ok", then the leak report
 *   LP_NUM_THREADS=1 /tmp/osmesa_repro destroy   # "ok", a larger report
 *
 * Not built by CMake: it checks the Debian library, not the project. */
#include <GL/osmesa.h>
#include <stdio.h>
#include <string.h>

int main(int argc, char **argv) {
  static unsigned char buffer[16 * 16 * 4];
  OSMesaContext context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
  if (!context || !OSMesaMakeCurrent(context, buffer, GL_UNSIGNED_BYTE, 16, 16)) return 1;
  if (argc > 1 && strcmp(argv[1], "destroy") == 0) OSMesaDestroyContext(context);
  puts("ok");
  fflush(stdout); /* before LeakSanitizer ends the process */
  return 0;
}
