// Reading a packing from two CSV files (disks and contacts), for packings from any simulator.
#pragma once

#include <cstdint>
#include <filesystem>
#include <istream>
#include <optional>
#include <string_view>
#include <vector>

#include "gn/core/vec.hpp"
#include "gn/network/packing.hpp"

namespace gn::network {

struct CsvPacking {
  Packing packing;                ///< canonical (duplicates merged)
  std::vector<std::int64_t> ids;  ///< disk id of each grain index
  std::size_t merged_duplicates = 0;
  std::size_t wall_contacts = 0;
};

/// One line of a contacts CSV, in terms of disk ids.
struct CsvContact {
  std::int64_t i = 0, j = 0;  ///< disk ids; j < 0 a wall
  double fn = 0.0, ft = 0.0;
  std::optional<Vec2> point;  ///< columns cx, cy, if the file has them
  int line = 0;               ///< line number, for messages
};

/// Contacts alone: header naming at least `i,j,fn`, optionally `ft` and `cx,cy` (the contact
/// point; both or neither). Every line has exactly the header's number of fields (so a stray
/// column or a decimal comma "1,5" is an error, not a shifted value). Throws gn::UsageError
/// "NAME:LINE: ..." on a missing column, a short or long line, a non-numeric or non-finite value
/// or F_n < 0.
std::vector<CsvContact> read_contacts_csv(std::istream& contacts, std::string_view name);

/// Disks: header naming at least `id,x,y,r` (any order, extra columns ignored; `r` may be
/// missing when `default_radius` is given), one disk per line, ids distinct integers >= 0.
/// Contacts: as read_contacts_csv; i and j are disk ids, a negative j is a wall contact (kept in
/// the packing, never an edge). Every line has exactly the header's number of fields.
/// Blank lines are skipped; fields are trimmed; no quoting. Duplicate contacts are merged by
/// canonicalize_contacts() (largest F_n kept, not summed).
/// Throws gn::UsageError "NAME:LINE: ..." on a missing column, a short or long line, a non-numeric
/// or non-finite value, an unknown or duplicate disk id, a self-contact or F_n < 0.
CsvPacking read_packing_csv(std::istream& disks, std::string_view disks_name,
                            std::istream& contacts, std::string_view contacts_name,
                            std::optional<Vec2> periodic_box = std::nullopt,
                            std::optional<double> default_radius = std::nullopt);

/// The same from files; throws gn::UsageError if a file cannot be opened.
CsvPacking read_packing_csv_files(const std::filesystem::path& disks,
                                  const std::filesystem::path& contacts,
                                  std::optional<Vec2> periodic_box = std::nullopt);

}  // namespace gn::network
