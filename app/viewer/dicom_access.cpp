#include "app/viewer/dicom_access.h"

namespace easel {

std::timed_mutex& dicomAccess() {
  static std::timed_mutex m;
  return m;
}

}  // namespace easel
