#include "vision/segmentation.h"

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "core/errors.h"

namespace vgrasp {

Segmenter::Segmenter(const VisionConfig& cfg) : cfg_(cfg) {}

const Segmentation& Segmenter::segment(const cv::Mat& grey, const Vec2& seed) {
  if (grey.empty() || grey.type() != CV_8UC1) throw InputError("segment: expected a non-empty 8-bit grey image");
  if (!std::isfinite(seed.x()) || !std::isfinite(seed.y())) throw InputError("seed: expected finite coordinates");
  const int sx = static_cast<int>(std::lround(seed.x()));
  const int sy = static_cast<int>(std::lround(seed.y()));
  if (sx < 0 || sy < 0 || sx >= grey.cols || sy >= grey.rows) {
    std::ostringstream os;
    os << "seed (" << seed.x() << ", " << seed.y() << ") lies outside the " << grey.cols << "x" << grey.rows << " image";
    throw InputError(os.str());
  }
  const int W = grey.cols, H = grey.rows;
  flood_mask_.create(H + 2, W + 2, CV_8UC1);
  flood_mask_.setTo(0);
  int flags = cfg_.connectivity | cv::FLOODFILL_MASK_ONLY | (255 << 8);
  if (cfg_.flood_range == "fixed") flags |= cv::FLOODFILL_FIXED_RANGE;
  const cv::Scalar tol(cfg_.flood_tolerance);
  cv::Rect box;
  cv::floodFill(grey, flood_mask_, cv::Point(sx, sy), cv::Scalar(), &box, tol, tol, flags);
  if (box.x <= 0 || box.y <= 0 || box.x + box.width >= W || box.y + box.height >= H) {
    std::ostringstream os;
    os << "the region grown from seed (" << sx << ", " << sy << ") reaches the image border: the seed lies on the"
       << " background, or the object is cut by the image's edge (seed grey " << static_cast<int>(grey.at<uchar>(sy, sx))
       << ", tolerance " << cfg_.flood_tolerance << ")";
    throw InputError(os.str());
  }
  Segmentation& r = result_;
  r.seed_grey = grey.at<uchar>(sy, sx);
  r.mask.create(H, W, CV_8UC1);
  r.mask.setTo(0);
  // Median-filter only the region's neighbourhood: the rest of the mask is zero.
  const int m = cfg_.median_size / 2 + 1;
  const cv::Rect roi = (box + cv::Size(2 * m, 2 * m) - cv::Point(m, m)) & cv::Rect(0, 0, W, H);
  const cv::Mat region = flood_mask_(roi + cv::Point(1, 1));
  if (cfg_.median_size > 1) {
    cv::medianBlur(region, filtered_, cfg_.median_size);
  } else {
    region.copyTo(filtered_);
  }
  filtered_.copyTo(r.mask(roi));
  // The filter can split a thin region; keep the part that holds the seed, or,
  // if the seed pixel itself was filtered away, keep the region as it stands.
  cv::Mat roi_mask = r.mask(roi);
  if (roi_mask.at<uchar>(sy - roi.y, sx - roi.x)) {
    keep_mask_.create(roi.height + 2, roi.width + 2, CV_8UC1);
    keep_mask_.setTo(0);
    cv::floodFill(roi_mask, keep_mask_, cv::Point(sx - roi.x, sy - roi.y), cv::Scalar(), nullptr, cv::Scalar(0),
                  cv::Scalar(0), 8 | cv::FLOODFILL_MASK_ONLY | (255 << 8) | cv::FLOODFILL_FIXED_RANGE);
    keep_mask_(cv::Rect(1, 1, roi.width, roi.height)).copyTo(roi_mask);
  }
  const cv::Moments mo = cv::moments(r.mask(roi), true);
  r.area_px = static_cast<long long>(std::llround(mo.m00));
  if (r.area_px < cfg_.min_area_px) {
    std::ostringstream os;
    os << "the region grown from seed (" << sx << ", " << sy << ") has " << r.area_px
       << " px, fewer than vision.min_area_px = " << cfg_.min_area_px << ": too small to grasp";
    throw InputError(os.str());
  }
  r.centroid = Vec2(roi.x + mo.m10 / mo.m00, roi.y + mo.m01 / mo.m00);
  r.bbox = cv::boundingRect(r.mask(roi)) + roi.tl();
  return r;
}

}  // namespace vgrasp
