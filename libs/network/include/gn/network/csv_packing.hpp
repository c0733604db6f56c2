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

/// Disks: header naming at least `id,x,y,r` (any order, extra columns ignored), one disk per
/// line, ids distinct integers >= 0. Contacts: header naming at least `i,j,fn`, optionally `ft`;
/// i and j are disk ids, a negative j is a wall contact (kept in the packing, never an edge).
/// Every line has exactly the header's number of fields (so a stray column or a decimal comma
/// "1,5" is an error, not a shifted value). Blank lines are skipped; fields are trimmed; no
/// quoting. Duplicate contacts are merged by
/// canonicalize_contacts() (largest F_n kept, not summed).
/// Throws gn::UsageError "NAME:LINE: ..." on a missing column, a short or long line, a non-numeric
/// or non-finite value, an unknown or duplicate disk id, a self-contact or F_n < 0.
CsvPacking read_packing_csv(std::istream& disks, std::string_view disks_name,
                            std::istream& contacts, std::string_view contacts_name,
                            std::optional<Vec2> periodic_box = std::nullopt);

/// The same from files; throws gn::UsageError if a file cannot be opened.
CsvPacking read_packing_csv_files(const std::filesystem::path& disks,
                                  const std::filesystem::path& contacts,
                                  std::optional<Vec2> periodic_box = std::nullopt);

}  // namespace gn::network
