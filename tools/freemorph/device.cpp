#include "tools/freemorph/device.h"

#include <utility>

#include "core/error.h"
#include "render_cuda/cuda_renderer.h"

namespace fm::cli {

FrameSource::FrameSource(Device device, const RenderSettings& settings, int count,
                         std::function<SceneData(int)> sceneAt, std::function<bool(int)> renders)
    : device_(device),
      settings_(settings),
      count_(count),
      sceneAt_(std::move(sceneAt)),
      renders_(std::move(renders)) {}

// The sequence waits for the frames still on the device before it goes.
FrameSource::~FrameSource() = default;

int FrameSource::NextIndex(int index) const {
  for (int i = index + 1; i < count_; ++i)
    if (!renders_ || renders_(i)) return i;
  return -1;
}

RenderedFrame FrameSource::Render(int index, const RenderControl& control) {
  RenderedFrame frame;
  if (device_ == Device::Cpu) {
    frame.scene = sceneAt_(index);
    frame.buffers = RenderFrame(frame.scene, settings_, control);
    return frame;
  }
  auto cancelled = [&] { return control.cancel && control.cancel->load(); };
  if (cancelled()) throw Cancelled();
  if (!sequence_) sequence_ = std::make_unique<CudaSequence>(settings_);
  if (queuedIndex_ != index) {
    // The first frame, or one the look-ahead did not foresee: whatever is queued is dropped.
    while (sequence_->Pending() > 0) sequence_->Wait();
    queuedScene_ = sceneAt_(index);
    sequence_->Submit(queuedScene_);
  }
  queuedIndex_ = -1;
  frame.scene = std::exchange(queuedScene_, {});
  if (const int next = cancelled() ? -1 : NextIndex(index); next >= 0) {
    queuedScene_ = sceneAt_(next);
    sequence_->Submit(queuedScene_);
    queuedIndex_ = next;
  }
  frame.buffers = sequence_->Wait(control.stats);
  if (control.progress) control.progress(1, 1);
  return frame;
}

}  // namespace fm::cli
