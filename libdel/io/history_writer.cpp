#include "libdel/io/history_writer.hpp"

#include <cmath>

#include "libdel/core/error.hpp"

namespace del::io {

HistoryWriter::HistoryWriter(h5::File f, std::size_t flush_rows) : file_(std::move(f)), flush_rows_(flush_rows) {}

HistoryWriter::HistoryWriter(const std::string& path, const HistoryLayout& layout, const Provenance& prov,
                             const std::vector<std::pair<std::string, const InputFile*>>& inputs,
                             std::size_t flush_rows)
    : file_(h5::File::create(path)), n_cols_(layout.columns.size()), n_dof_(layout.n_dof), flush_rows_(flush_rows) {
  DEL_CHECK(!layout.columns.empty() && layout.columns.front() == "time",
            path << ": the first history column must be 'time'");
  const auto& r = file_->root();
  write_contract(r, schema::history.name, schema::history.version, new_uuid(), prov);
  for (const auto& [role, in] : inputs) {
    r.set_attr("input." + role + ".uuid", in->uuid());
    r.set_attr("input." + role + ".path", in->path());
  }
  r.set_attr("root_chord", layout.root_chord);
  r.set_attr("first_bending_hz", layout.first_bending_hz);
  r.set_attr("dof_per_node", layout.dof_per_node);
  r.write_strings("series_columns", layout.columns);
  series_.emplace(r, "series", n_cols_, 512);
  if (n_dof_ > 0) {
    const auto s = r.create_group("state");
    state_t_.emplace(s, "time", 1, 64);
    state_q_.emplace(s, "displacement", n_dof_, 16);
    state_v_.emplace(s, "velocity", n_dof_, 16);
  }
  file_->flush();
}

HistoryWriter HistoryWriter::resume(const std::string& path, std::size_t series_rows, std::size_t state_rows,
                                    std::size_t flush_rows) {
  HistoryWriter w(h5::File::open_readwrite(path), flush_rows);
  const auto& r = w.file_->root();
  w.series_.emplace(h5::Appendable::open(r, "series"));
  w.n_cols_ = w.series_->columns();
  DEL_REQUIRE(w.series_->rows() >= series_rows,
              path << ": holds " << w.series_->rows() << " history rows, the checkpoint expects " << series_rows);
  w.series_->truncate(series_rows);
  if (r.has("state")) {
    const auto s = r.open_group("state");
    w.state_t_.emplace(h5::Appendable::open(s, "time"));
    w.state_q_.emplace(h5::Appendable::open(s, "displacement"));
    w.state_v_.emplace(h5::Appendable::open(s, "velocity"));
    w.n_dof_ = w.state_v_->columns();
    DEL_REQUIRE(w.state_t_->rows() >= state_rows,
                path << ": holds " << w.state_t_->rows() << " state samples, the checkpoint expects " << state_rows);
    for (auto* a : {&*w.state_t_, &*w.state_q_, &*w.state_v_}) a->truncate(state_rows);
  }
  w.file_->flush();
  return w;
}

HistoryWriter::HistoryWriter(HistoryWriter&& o) noexcept
    : file_(std::move(o.file_)),
      series_(std::move(o.series_)),
      state_t_(std::move(o.state_t_)),
      state_q_(std::move(o.state_q_)),
      state_v_(std::move(o.state_v_)),
      series_buf_(std::move(o.series_buf_)),
      t_buf_(std::move(o.t_buf_)),
      q_buf_(std::move(o.q_buf_)),
      v_buf_(std::move(o.v_buf_)),
      n_cols_(o.n_cols_),
      n_dof_(o.n_dof_),
      flush_rows_(o.flush_rows_) {
  o.file_.reset();  // the moved-from writer must not flush on destruction
}

HistoryWriter::~HistoryWriter() {
  if (!file_) return;  // moved from
  try {
    flush();
  } catch (...) {
    // A destructor must not throw; the rows since the last flush are the only loss.
  }
}

void HistoryWriter::add_series(std::span<const double> row) {
  DEL_CHECK(row.size() == n_cols_, "history: row of " << row.size() << " values, expected " << n_cols_);
  series_buf_.insert(series_buf_.end(), row.begin(), row.end());
  if (series_buf_.size() >= flush_rows_ * n_cols_) flush();
}

void HistoryWriter::add_state(double time, std::span<const double> q, std::span<const double> v) {
  DEL_CHECK(n_dof_ > 0 && q.size() == n_dof_ && v.size() == n_dof_,
            "history: state of " << q.size() << "/" << v.size() << " values, expected " << n_dof_);
  t_buf_.push_back(time);
  q_buf_.insert(q_buf_.end(), q.begin(), q.end());
  v_buf_.insert(v_buf_.end(), v.begin(), v.end());
  if (t_buf_.size() >= std::max<std::size_t>(1, flush_rows_ / 16)) flush();
}

std::size_t HistoryWriter::state_rows() const { return state_t_ ? state_t_->rows() + t_buf_.size() : 0; }

void HistoryWriter::flush() {
  if (!series_buf_.empty()) series_->append(series_buf_);
  if (!t_buf_.empty()) {
    state_t_->append(t_buf_);
    state_q_->append(q_buf_);
    state_v_->append(v_buf_);
  }
  series_buf_.clear();
  t_buf_.clear();
  q_buf_.clear();
  v_buf_.clear();
  file_->flush();
}

}  // namespace del::io
