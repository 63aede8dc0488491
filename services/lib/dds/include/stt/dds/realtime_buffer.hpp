// Latest-value hand-over from a non-realtime writer thread (the DDS listener) to one realtime
// reader thread (a control loop), in the spirit of ros2_control's RealtimeBuffer: the reader never
// blocks and never allocates. The writer copies into its own slot under a mutex; the reader, with
// try_lock only, swaps that slot with its own when something new is there and returns a pointer
// to its slot, which stays valid and unchanged until its next read(). No middleware include.
#pragma once

#include <mutex>

namespace stt::dds {

template <class T>
class RealtimeBuffer {
 public:
  RealtimeBuffer() = default;
  RealtimeBuffer(const RealtimeBuffer&) = delete;
  RealtimeBuffer& operator=(const RealtimeBuffer&) = delete;

  // Writer thread: stores `value` as the newest (may wait for the reader's swap, never longer).
  // Copy-assignment into the kept slot reuses its storage once it is large enough.
  void write(const T& value) {
    std::lock_guard<std::mutex> lock(mutex_);
    *writer_slot_ = value;
    fresh_ = true;
  }

  // Reader thread: the newest value it could take without waiting, or nullptr when none has been
  // written yet. Never blocks, never allocates.
  const T* read() {
    if (mutex_.try_lock()) {
      if (fresh_) {
        T* swapped = reader_slot_;
        reader_slot_ = writer_slot_;
        writer_slot_ = swapped;
        fresh_ = false;
        has_value_ = true;
      }
      mutex_.unlock();
    }
    return has_value_ ? reader_slot_ : nullptr;
  }

 private:
  std::mutex mutex_;
  T slots_[2]{};
  T* writer_slot_ = &slots_[0];
  T* reader_slot_ = &slots_[1];
  bool fresh_ = false;      // guarded by mutex_
  bool has_value_ = false;  // reader thread only
};

}  // namespace stt::dds
