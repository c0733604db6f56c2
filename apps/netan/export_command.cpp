#include "commands.hpp"
#include "gn/core/error.hpp"
namespace gn::netan {
int export_command(int, char**) { usage_error("not yet"); }
}  // namespace gn::netan
