#include "teleop/recording/async_recorder.h"

namespace teleop::recording {

AsyncEpisodeRecorder::AsyncEpisodeRecorder(const std::string& path, const EpisodeInfo& info)
    : path_(path),
      rec_(path, info),
      frames_(info.cameras.size(), 0),
      repeated_(info.cameras.size(), 0) {
  thread_ = std::thread([this] { run(); });
}

AsyncEpisodeRecorder::~AsyncEpisodeRecorder() {
  if (finished_) return;
  try {
    finish("abandoned");
  } catch (...) {  // a destructor never throws; finish() was the place to report it
  }
}

void AsyncEpisodeRecorder::push(const TickRecord& r) {
  Item it;
  it.record = r;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    queue_.push_back(std::move(it));
  }
  cv_.notify_one();
}

void AsyncEpisodeRecorder::push_frame(size_t camera, std::vector<std::uint8_t> rgb,
                                      std::int64_t source_tick) {
  Item it;
  it.frame = true;
  it.camera = camera;
  it.tick = source_tick;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!rgb.empty() && queued_bytes_ + rgb.size() > kMaxQueuedFrameBytes) {
      ++dropped_;  // the writer is behind: repeat the previous frame instead
      rgb.clear();
    }
    queued_bytes_ += rgb.size();
    it.rgb = std::move(rgb);
    queue_.push_back(std::move(it));
  }
  cv_.notify_one();
}

void AsyncEpisodeRecorder::run() {
  std::deque<Item> batch;
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      cv_.wait(lock, [this] { return closing_ || !queue_.empty(); });
      if (queue_.empty() && closing_) return;
      batch.swap(queue_);
    }
    std::size_t bytes = 0;
    for (const Item& it : batch) {
      if (it.frame) {
        rec_.add_frame(it.camera, it.rgb.empty() ? nullptr : it.rgb.data(), it.tick);
        bytes += it.rgb.size();
      } else {
        rec_.add(it.record);
      }
    }
    batch.clear();
    std::lock_guard<std::mutex> lock(mutex_);
    queued_bytes_ -= bytes;
    ticks_ = rec_.raw_rows();
    act_rows_ = rec_.act_rows();
    for (size_t i = 0; i < frames_.size(); ++i) {
      frames_[i] = rec_.frames(i);
      repeated_[i] = rec_.repeated_frames(i);
    }
  }
}

void AsyncEpisodeRecorder::finish(const std::string& outcome) {
  if (finished_) return;
  finished_ = true;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
  }
  cv_.notify_one();
  if (thread_.joinable()) thread_.join();
  rec_.finish(outcome);
  std::lock_guard<std::mutex> lock(mutex_);
  for (size_t i = 0; i < frames_.size(); ++i) {
    frames_[i] = rec_.frames(i);
    repeated_[i] = rec_.repeated_frames(i);
  }
}

long long AsyncEpisodeRecorder::ticks() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return ticks_;
}
long long AsyncEpisodeRecorder::act_rows() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return act_rows_;
}
long long AsyncEpisodeRecorder::frames(size_t camera) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return camera < frames_.size() ? frames_[camera] : 0;
}
long long AsyncEpisodeRecorder::repeated_frames(size_t camera) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return camera < repeated_.size() ? repeated_[camera] : 0;
}
long long AsyncEpisodeRecorder::dropped_frames() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return dropped_;
}

}  // namespace teleop::recording
