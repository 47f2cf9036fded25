#include "roboflow/core/heap.h"

#include <malloc.h>

namespace roboflow::core {

void ReturnFreeHeapPages() { ::malloc_trim(0); }

}  // namespace roboflow::core
