// The statistics of every state (schemas/views.sql defines states and quantities; the table
// state_statistics of schemas/009_statistics.sql holds the numbers): the views' creation and the
// one computation of n, mean and both CIs that every reader of a state uses.
#pragma once

#include "gn/store/database.hpp"

namespace gn::store {

/// (Re)creates the state views: schemas/views.sql, then state_part_summary and state_summary
/// with one group of columns (q_mean, q_var, q_ci, q_ci_paper, q_tau, q_n_eff, q_reliable) per
/// quantity of a whole packing in the view `quantities`. Part of a migration: runs inside the
/// caller's transaction.
void create_state_views(Database& db);

/// Recomputes state_statistics from the view state_values: per analysis, state, quantity and x,
/// the whole state (part 0) and its two halves (parts 1, 2, with the whole state's tau), each with
/// gn::stats::estimate_mean. Every command that changes what a state holds (new metrics, a
/// transient, a merge) calls it inside the transaction of its change, so the table never
/// describes other rows than the views select. Runs inside the caller's transaction.
void refresh_state_statistics(Database& db);

}  // namespace gn::store
