// libjpeg's error handling, shared by the JPEG reader/writer and the frame-header reader: libjpeg
// reports errors by calling error_exit, which must not return, so it longjmps back to the caller's
// setjmp with the message kept. Trivially destructible, like everything in those frames.
//
//   JpegError error;
//   info.err = jpeg_std_error(&error.manager);
//   error.manager.error_exit = on_jpeg_error;
//   if (setjmp(error.jump)) return fail(..., error.message);
#pragma once

#include <jpeglib.h>

#include <csetjmp>

namespace flythrough::jpeg_detail {

struct JpegError {
  jpeg_error_mgr manager;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX] = {};
};

[[noreturn]] inline void on_jpeg_error(j_common_ptr info) {
  auto* error = reinterpret_cast<JpegError*>(info->err);
  (*info->err->format_message)(info, error->message);
  std::longjmp(error->jump, 1);
}

}  // namespace flythrough::jpeg_detail
