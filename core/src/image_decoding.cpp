#include "image_decoding.h"

#include "ctab/image_io.h"

#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <png.h>

// jpeglib.h needs size_t and FILE declared first.
#include <jpeglib.h>

namespace ctab::detail {
namespace {

// --- PNG: setjmp only in functions without C++ objects that need destructors ---

struct PngSource {
  const std::uint8_t* data;
  std::size_t size, pos;
  char error[200];
};

void pngError(png_structp png, png_const_charp message) {
  auto* src = static_cast<PngSource*>(png_get_error_ptr(png));
  std::snprintf(src->error, sizeof src->error, "%s", message);
  png_longjmp(png, 1);
}
void pngWarning(png_structp, png_const_charp) {}  // warnings do not stop a decode

void pngRead(png_structp png, png_bytep out, png_size_t n) {
  auto* src = static_cast<PngSource*>(png_get_io_ptr(png));
  if (n > src->size - src->pos) png_error(png, "the file ends early");
  std::memcpy(out, src->data + src->pos, n);
  src->pos += n;
}

bool pngReadHeader(png_structp png, png_infop info, PngSource* src, png_uint_32* w, png_uint_32* h,
                   int* channels) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_read_fn(png, src, pngRead);
  png_read_info(png, info);
  // Everything to 8 bits per channel: palettes to RGB, low-bit grey expanded, 16 bits cut.
  png_set_expand(png);
  png_set_strip_16(png);
  png_read_update_info(png, info);
  *w = png_get_image_width(png, info);
  *h = png_get_image_height(png, info);
  *channels = png_get_channels(png, info);
  return true;
}

bool pngReadRows(png_structp png, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_image(png, rows);
  png_read_end(png, nullptr);
  return true;
}

// --- JPEG: the same, with libjpeg's error manager ---

struct JpegErrors {
  jpeg_error_mgr manager;
  std::jmp_buf jump;
  char error[JMSG_LENGTH_MAX];
};

void jpegExit(j_common_ptr info) {
  auto* errors = reinterpret_cast<JpegErrors*>(info->err);
  (*info->err->format_message)(info, errors->error);
  std::longjmp(errors->jump, 1);
}
void jpegMessage(j_common_ptr) {}  // corrupt-data warnings: the decode goes on

bool jpegReadHeader(jpeg_decompress_struct* jpeg, JpegErrors* errors, const Bytes* bytes) {
  if (setjmp(errors->jump)) return false;
  jpeg_create_decompress(jpeg);
  jpeg_mem_src(jpeg, bytes->data(), static_cast<unsigned long>(bytes->size()));
  jpeg_read_header(jpeg, TRUE);
  jpeg->out_color_space = jpeg->num_components == 1 ? JCS_GRAYSCALE : JCS_RGB;
  jpeg_start_decompress(jpeg);
  return true;
}

bool jpegReadRows(jpeg_decompress_struct* jpeg, JpegErrors* errors, std::uint8_t* out,
                  std::size_t rowBytes) {
  if (setjmp(errors->jump)) return false;
  while (jpeg->output_scanline < jpeg->output_height) {
    JSAMPROW row = out + jpeg->output_scanline * rowBytes;
    jpeg_read_scanlines(jpeg, &row, 1);
  }
  jpeg_finish_decompress(jpeg);
  return true;
}


}  // namespace

bool isPng(const Bytes& b) {
  return b.size() >= 8 && png_sig_cmp(b.data(), 0, 8) == 0;
}
bool isJpeg(const Bytes& b) {
  return b.size() >= 3 && b[0] == 0xFF && b[1] == 0xD8 && b[2] == 0xFF;
}

Result<DecodedImage> decodePng(const Bytes& bytes, const std::string& path) {
  PngSource src{bytes.data(), bytes.size(), 0, {0}};
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &src, pngError, pngWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    return fileError(path, "cannot decode PNG: out of memory");
  }
  DecodedImage out;
  png_uint_32 w = 0, h = 0;
  bool ok = pngReadHeader(png, info, &src, &w, &h, &out.channels);
  if (const std::string problem = ok ? imageSizeProblem(w, h) : ""; !problem.empty()) {
    std::snprintf(src.error, sizeof src.error, "%s", problem.c_str());
    ok = false;
  }
  if (ok) {
    out.width = static_cast<int>(w);
    out.height = static_cast<int>(h);
    out.pixels.resize(static_cast<std::size_t>(w) * h * static_cast<std::size_t>(out.channels));
    std::vector<png_bytep> rows(h);
    for (png_uint_32 y = 0; y < h; ++y)
      rows[y] = &out.pixels[static_cast<std::size_t>(y) * w * out.channels];
    ok = pngReadRows(png, rows.data());
  }
  png_destroy_read_struct(&png, &info, nullptr);
  if (!ok) return fileError(path, std::string("cannot decode PNG: ") + src.error);
  return out;
}

Result<DecodedImage> decodeJpeg(const Bytes& bytes, const std::string& path) {
  jpeg_decompress_struct jpeg{};
  JpegErrors errors{};
  jpeg.err = jpeg_std_error(&errors.manager);
  errors.manager.error_exit = jpegExit;
  errors.manager.output_message = jpegMessage;
  DecodedImage out;
  bool ok = jpegReadHeader(&jpeg, &errors, &bytes);
  if (const std::string problem =
          ok ? imageSizeProblem(jpeg.output_width, jpeg.output_height) : "";
      !problem.empty()) {
    std::snprintf(errors.error, sizeof errors.error, "%s", problem.c_str());
    ok = false;
  }
  if (ok) {
    out.width = static_cast<int>(jpeg.output_width);
    out.height = static_cast<int>(jpeg.output_height);
    out.channels = jpeg.output_components;
    const std::size_t rowBytes = static_cast<std::size_t>(out.width) * out.channels;
    out.pixels.resize(rowBytes * out.height);
    ok = jpegReadRows(&jpeg, &errors, out.pixels.data(), rowBytes);
  }
  jpeg_destroy_decompress(&jpeg);
  if (!ok) return fileError(path, std::string("cannot decode JPEG: ") + errors.error);
  return out;
}

}  // namespace ctab::detail
