#include "link/faulty_channel.h"

#include <algorithm>

namespace blaberus::hardware {

FaultyChannel::FaultyChannel(std::unique_ptr<ByteChannel> inner) : inner_(std::move(inner)) {}

void FaultyChannel::send(std::span<const std::uint8_t> bytes) {
  release_due(Clock::now());
  if (record_) recorded_.emplace_back(bytes.begin(), bytes.end());
  if (drop_ > 0) {
    --drop_;
    return;
  }
  scratch_.assign(bytes.begin(), bytes.end());
  if (corrupt_ > 0 && scratch_.size() > kCorruptOffset) {
    --corrupt_;
    scratch_[kCorruptOffset] ^= 0xFF;
  }
  if (hold_) {
    hold_ = false;
    if (!held_.empty()) emit(held_);  // held twice in a row: the first goes now
    held_ = scratch_;
    return;
  }
  emit(scratch_);
  if (!held_.empty()) {
    emit(held_);
    held_.clear();
  }
}

void FaultyChannel::emit(std::span<const std::uint8_t> bytes) {
  if (delay_.count() <= 0) {
    inner_->send(bytes);
    return;
  }
  delayed_.emplace_back(Clock::now() + delay_, std::vector<std::uint8_t>(bytes.begin(), bytes.end()));
}

void FaultyChannel::release_due(Clock::time_point now) {
  while (!delayed_.empty() && delayed_.front().first <= now) {
    inner_->send(delayed_.front().second);
    delayed_.pop_front();
  }
}

int FaultyChannel::receive(std::span<std::uint8_t> buffer, Clock::time_point deadline) {
  for (;;) {
    const auto now = Clock::now();
    release_due(now);
    // Wake for the next delayed frame if it is due before the deadline.
    const auto until = delayed_.empty() ? deadline : std::min(deadline, delayed_.front().first);
    const int n = inner_->receive(buffer, until);
    if (n > 0 || until >= deadline) {
      release_due(Clock::now());
      return n;
    }
  }
}

}  // namespace blaberus::hardware
