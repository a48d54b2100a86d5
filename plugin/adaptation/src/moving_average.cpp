// Fixed-window moving average (the reference displayed F^_t through a 30 ms one).
#include <pushbench/adaptation/adaptation.hpp>

namespace pb::adaptation {

MovingAverage::MovingAverage(int dim, int length)
    : buffer_(Eigen::MatrixXd::Zero(dim, std::max(1, length))), mean_(Eigen::VectorXd::Zero(dim)) {}

void MovingAverage::reset() {
  buffer_.setZero();
  mean_.setZero();
  next_ = 0;
  count_ = 0;
}

const Eigen::VectorXd& MovingAverage::push(const Eigen::Ref<const Eigen::VectorXd>& x) {
  buffer_.col(next_) = x;
  next_ = (next_ + 1) % static_cast<int>(buffer_.cols());
  if (count_ < buffer_.cols()) ++count_;
  // Sum the window each time (no running sum, so no drift); the window is short.
  mean_.setZero();
  for (int i = 0; i < count_; ++i) mean_ += buffer_.col(i);
  mean_ /= static_cast<double>(count_);
  return mean_;
}

}  // namespace pb::adaptation
