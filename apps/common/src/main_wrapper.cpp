// Error-to-exit-code mapping shared by the tools.
#include "gn/app/main_wrapper.hpp"

#include <fmt/format.h>

#include <boost/program_options/errors.hpp>
#include <exception>

#include "gn/core/error.hpp"

namespace gn::app {

int run_main(const char* tool, const std::function<int()>& body) {
  try {
    return body();
  } catch (const UsageError& e) {
    fmt::print(stderr, "{}: error: {}\n", tool, one_line(e.what()));
    return kExitUsage;
  } catch (const boost::program_options::error& e) {
    fmt::print(stderr, "{}: error: {} (see {} --help)\n", tool, one_line(e.what()), tool);
    return kExitUsage;
  } catch (const std::exception& e) {
    fmt::print(stderr, "{}: error: {}\n", tool, one_line(e.what()));
    return kExitFailure;
  }
}

}  // namespace gn::app
