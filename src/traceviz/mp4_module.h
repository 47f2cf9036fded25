// The C interface of libroboflow_mp4.so (mp4_module.cc), which video.cc
// loads with dlopen when an MP4 is asked for. C, so that dlsym finds the
// names; the writer is opaque.
#pragma once

extern "C" {

// A writer for `path`, or null when OpenCV's FFmpeg backend cannot open one
// with `fourcc` (4 characters).
void* roboflow_mp4_open(const char* path, const char* fourcc, double fps, int width, int height);
// Appends one frame: `height` rows of `width` BGR pixels. 0 on failure.
int roboflow_mp4_write_bgr(void* writer, const unsigned char* bgr, int width, int height);
// Finishes the file and frees the writer.
void roboflow_mp4_close(void* writer);

}  // extern "C"
