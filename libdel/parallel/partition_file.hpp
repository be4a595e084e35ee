#pragma once
// part-<N>x<L>.h5 (schema del.partition/1, docs/partition.md): a partition written once and
// reused by every run on that mesh and rank count.
#include <string>

#include "libdel/io/product.hpp"
#include "libdel/parallel/partition.hpp"

namespace del::par {

void write_partition(const io::OutputFile& out, const Partition& p);
/// Reads the whole partition; `mesh` (when given) must be the file it was made from, and
/// `n_ranks` (when > 0) must match, or the message names the partition command to rerun.
Partition read_partition(const io::InputFile& in, const io::InputFile* mesh, int n_ranks);

}  // namespace del::par
