// wfc::formatVersion (wfc/wfc.h): the container's one version, for callers
// such as `wfc --version` that must not write it by hand.
#include "container/container.h"
#include "wfc/wfc.h"

namespace wfc {

uint32_t formatVersion() { return kFormatVersion; }

}  // namespace wfc
