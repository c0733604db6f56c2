// Packings written by other simulators (LAMMPS and LIGGGHTS dumps, extended XYZ, CSV) read as
// network packings: the parsing of `netan import`, which stores them as snapshots.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "gn/network/packing.hpp"

namespace gn::network {

/// A whole input file: its name (for messages) and its bytes.
struct TextFile {
  std::string name;
  std::string text;
};

/// The box of an imported packing, in the file's coordinates. Either periodic in x and y
/// (minimum-image contacts), or walls at x = x0 and x = x1 and a floor at y = y0 (y1 is the top
/// of the box, not a wall). Boxes periodic in one direction only are refused.
struct ImportBox {
  double x0 = 0.0, x1 = 0.0, y0 = 0.0, y1 = 0.0;
  bool periodic = false;
};

/// Per-grain state a file may carry besides the geometry; each vector is empty or has one value
/// per grain.
struct GrainMotion {
  std::vector<double> vx, vy, fx, fy, omega;
};

/// One packing read from a file: a timestep of a LAMMPS dump, a frame of an extended XYZ
/// file, or one (disks, contacts) pair of CSV files. Lengths and forces keep the file's units.
struct ImportedFrame {
  std::int64_t timestep = 0;   ///< LAMMPS: the dump's timestep; others: the frame index
  std::optional<double> time;  ///< simulated time, if the file states it
  std::map<std::string, std::string> info;  ///< extxyz: the other key=value pairs of the comment
  std::vector<std::int64_t> ids;            ///< source id of grain k, strictly increasing
  /// Grain k is the grain with the k-th smallest source id. Canonical: each contact once, a
  /// grain pair as (i, j) with i < j, F_n >= 0 and F_t on grain i along t = (-n_y, n_x), n
  /// from j to i; every contact has its point (given by the file, else on the line of centres,
  /// see pair_contact_offset). periodic_box is set for periodic boxes.
  Packing packing;
  GrainMotion motion;
  ImportBox box;
  std::size_t dropped_pairs = 0;      ///< pair rows whose disks do not overlap (LAMMPS)
  std::size_t clipped_fn = 0;         ///< contacts with F_n < 0 (damping) stored with F_n = 0
  std::size_t merged_duplicates = 0;  ///< pair rows that listed a contact a second time
};

/// Reading options.
struct ImportOptions {
  /// Radius of every grain, for files without a radius (or diameter) column.
  std::optional<double> radius;
  /// LAMMPS dump local: the meaning of each ENTRIES column, in order (empty: from the column
  /// names). Words: id1, id2 (atom ids; the force is the force on id1), fx, fy (a component of
  /// the force on id1; repeated fx/fy columns are summed, e.g. the normal part fx fy and the
  /// tangential part p1 p2 of compute pair/local with a gran pair style), fn, ft (the force on
  /// id1 along n and t as in PackingContact), cx, cy (contact point), "-" (ignored).
  std::vector<std::string> pair_columns;
  /// CSV (and extended XYZ without a Lattice): the box. Default for CSV: walls and floor at the
  /// outermost grain edges (bounding box of the disks).
  std::optional<ImportBox> box;
};

/// LAMMPS text dumps (LIGGGHTS writes the same): `dump custom` files of the grains and
/// `dump local` files of the pair forces, in any number and order (told apart by their NUMBER OF
/// ATOMS or NUMBER OF ENTRIES item), each with one or more timesteps; a packing per timestep of
/// the grain dumps, with the pair rows of the same timestep. Grain columns: id; x y (or xu yu,
/// xs ys); radius or diameter (else ImportOptions::radius); optional z (must be one value: 2D),
/// vx vy fx fy omegaz. Pair rows whose disks do not overlap (a neighbour list also lists close
/// pairs) are dropped; F_n is the force on the first atom projected on the line of centres, F_t
/// the rest. Throws gn::UsageError "NAME:LINE: ..." on a triclinic or 3D box, a box periodic in
/// only one of x and y, missing columns, unknown ids or timesteps without a partner.
std::vector<ImportedFrame> read_lammps_dumps(std::span<const TextFile> files,
                                             const ImportOptions& options);

/// Extended XYZ (what `netan export --format extxyz` writes; ASE and OVITO read and write it):
/// the frames of every .extxyz file in order, and their contacts from the CSV files among
/// `files` (same columns as read_contacts_csv, ids as the `id` property, else 0-based row index),
/// one CSV per frame in the same order. Properties: pos (2 or 3 columns), radius (else
/// ImportOptions::radius), optional id, velo, force, omega. Lattice must be orthogonal in x, y;
/// pbc "T T" or "F F" in x, y; Origin (OVITO) shifts the box.
std::vector<ImportedFrame> read_extxyz(std::span<const TextFile> files,
                                       const ImportOptions& options);

/// CSV pairs as `netan file` reads them (see read_packing_csv): files alternate disks,
/// contacts, one packing per pair. Wall contacts (j < 0) need their contact point (cx, cy).
std::vector<ImportedFrame> read_csv_pairs(std::span<const TextFile> files,
                                          const ImportOptions& options);

}  // namespace gn::network
