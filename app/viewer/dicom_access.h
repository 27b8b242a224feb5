#pragma once
// The viewer reads DICOM on two threads, the scene loader's and the series picker's scan, but
// GDCM's trace stream is process-wide (data/io/gdcm_messages.h: DICOM reads must not overlap).
// Each holds this lock while it reads; timed, so that a load waiting for it stays cancellable.
#include <mutex>

namespace easel {

std::timed_mutex& dicomAccess();

}  // namespace easel
