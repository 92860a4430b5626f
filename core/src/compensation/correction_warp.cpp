#include "ctab/correction_warp.h"

#include <opencv2/imgproc.hpp>

namespace ctab {

struct CorrectionWarp::Maps {
  int width = 0, height = 0;
  cv::Mat fixedXY, fixedFraction;  // cv::convertMaps' fast form of the float maps
};

Result<CorrectionWarp> CorrectionWarp::build(const RollingShutterMotion& motion,
                                             CompensationModel model) {
  const PinholeCamera& cam = motion.spec().camera;
  if (cam.width > 32767 || cam.height > 32767)
    return Error{"warp: images up to 32767 pixels a side"};
  // Scratch kept per thread: a fresh 2.4 MB every frame costs more in page faults
  // than the map itself.
  thread_local std::vector<float> xs, ys;
  motion.recordedGrid(model, xs, ys);
  const cv::Mat mapX(cam.height, cam.width, CV_32FC1, xs.data()),
      mapY(cam.height, cam.width, CV_32FC1, ys.data());
  auto maps = std::make_shared<Maps>();
  maps->width = cam.width;
  maps->height = cam.height;
  cv::convertMaps(mapX, mapY, maps->fixedXY, maps->fixedFraction, CV_16SC2);
  CorrectionWarp warp;
  warp.maps_ = std::move(maps);
  return warp;
}

int CorrectionWarp::width() const {
  return maps_ ? maps_->width : 0;
}
int CorrectionWarp::height() const {
  return maps_ ? maps_->height : 0;
}

Status CorrectionWarp::apply(const ImageView& recorded, YcbcrImage& corrected) const {
  if (Status s = validate(recorded); !s) return s;
  if (recorded.width != maps_->width || recorded.height != maps_->height)
    return Error{"warp: the frame is " + std::to_string(recorded.width) + "x" +
                 std::to_string(recorded.height) + ", the camera " + std::to_string(maps_->width) +
                 "x" + std::to_string(maps_->height)};
  YcbcrImage packed;
  const std::uint8_t* data = recorded.data;
  int stride = recorded.stride;
  if (recorded.format != PixelFormat::Ycbcr444) {
    packed = toYcbcr444(recorded);
    data = packed.pixels.data();
    stride = packed.width * 3;
  }
  const cv::Mat src(recorded.height, recorded.width, CV_8UC3, const_cast<std::uint8_t*>(data),
                    std::size_t(stride));
  corrected.width = recorded.width;
  corrected.height = recorded.height;
  corrected.pixels.resize(std::size_t(recorded.width) * recorded.height * 3);
  cv::Mat dst(recorded.height, recorded.width, CV_8UC3, corrected.pixels.data());
  cv::remap(src, dst, maps_->fixedXY, maps_->fixedFraction, cv::INTER_LINEAR, cv::BORDER_CONSTANT,
            cv::Scalar(0, 128, 128));
  return {};
}

}  // namespace ctab
