#pragma once
#include "halo/Context.h"

namespace halo::detail {
std::unique_ptr<GLContext> createOSMesa();
std::unique_ptr<GLContext> createEGL();
/// "renderer, version" of the current context, looked up through the loader.
std::string glDescription(const ProcLoader& loader);
} // namespace halo::detail
