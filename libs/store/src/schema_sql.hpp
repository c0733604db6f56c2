// The migration scripts compiled in from schemas/*.sql (private to gn::store).
#pragma once

#include <string_view>
#include <vector>

namespace gn::store::detail {

/// migrations()[v] takes a database from user_version v to v + 1.
const std::vector<std::string_view>& migrations();

/// schemas/views.sql: the state views, applied after the migrations.
std::string_view state_views();

}  // namespace gn::store::detail
