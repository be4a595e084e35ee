// The file contract: atomic write, provenance attributes, schema and lineage checks, and
// the error messages a user sees for wrong, missing or truncated files.
#include <boost/test/unit_test.hpp>
#include <filesystem>
#include <fstream>

#include "libdel/core/error.hpp"
#include "libdel/io/product.hpp"
#include "tests/support/temp_dir.hpp"

namespace fs = std::filesystem;
using del::io::InputFile;
using del::io::OutputFile;

namespace {
using del::test::TempDir;
const del::io::Provenance prov{"test", "test --x", "x = 1\n"};

// Runs f, expects a del::Error with code 3 whose message contains `needle`.
template <class F>
void expect_bad_input(F f, const std::string& needle) {
  try {
    f();
    BOOST_FAIL("expected an error mentioning '" << needle << "'");
  } catch (const del::Error& e) {
    BOOST_TEST(static_cast<int>(e.code()) == 3);
    BOOST_TEST(std::string(e.what()).find(needle) != std::string::npos, "message: " << e.what());
  }
}
}  // namespace

BOOST_AUTO_TEST_CASE(atomic_write_leaves_nothing_until_commit) {
  TempDir d("io");
  const auto path = d.file("a.h5");
  {
    OutputFile out(path, "del.test", 1, prov);
    out.root().write("x", std::vector<double>{1, 2, 3});
    BOOST_TEST(!fs::exists(path));  // only the temporary exists while writing
  }                                 // destroyed without commit: as after an exception
  BOOST_TEST(!fs::exists(path));
  BOOST_TEST(fs::is_empty(d.path()));  // temporary removed too
  {
    OutputFile out(path, "del.test", 1, prov);
    out.root().write("x", std::vector<double>{1, 2, 3, 4, 5, 6}, {2, 3});
    out.commit();
  }
  BOOST_TEST(fs::exists(path));
  InputFile in(path, "del.test", 1);
  del::h5::Dims dims;
  const auto x = in.root().read<double>("x", {0, 3}, &dims);
  BOOST_TEST(dims[0] == 2u);
  BOOST_TEST(x[5] == 6.0);
  BOOST_TEST(in.root().attr_string("producer").find("test") == 0);
  BOOST_TEST(in.root().attr_string("command_line") == "test --x");
  BOOST_TEST(in.root().attr_string("config") == "x = 1\n");
  BOOST_TEST(in.uuid().size() == 36u);
  BOOST_TEST(in.root().attr_string("created").back() == 'Z');
}

BOOST_AUTO_TEST_CASE(schema_and_shape_errors_name_the_fault) {
  TempDir d("io");
  const auto path = d.file("w.h5");
  {
    OutputFile out(path, "del.wing", 2, prov);
    out.root().write("nodes", std::vector<double>(12, 0.0), {4, 3});
    out.commit();
  }
  expect_bad_input([&] { InputFile(path, "del.mesh", 1); }, "expected 'del.mesh");
  expect_bad_input([&] { InputFile(path, "del.wing", 1); }, "up to version 1");
  InputFile in(path, "del.wing", 2);
  expect_bad_input([&] { (void)in.root().read<double>("tris"); }, "tris: dataset is missing");
  expect_bad_input([&] { (void)in.root().read<double>("nodes", {0, 2}); }, "expected shape (any x 2), found (4 x 3)");
  expect_bad_input([&] { (void)in.root().read<std::int32_t>("nodes"); }, "expected int32");
}

BOOST_AUTO_TEST_CASE(truncated_and_foreign_files_are_refused) {
  TempDir d("io");
  const auto path = d.file("t.h5");
  {
    OutputFile out(path, "del.test", 1, prov);
    out.root().write("x", std::vector<double>(100000, 1.0));
    out.commit();
  }
  fs::resize_file(path, fs::file_size(path) / 2);
  expect_bad_input(
      [&] {
        InputFile in(path, "del.test", 1);
        (void)in.root().read<double>("x");
      },
      "t.h5");
  std::ofstream(d.file("text.h5")) << "not hdf5\n";
  expect_bad_input([&] { InputFile(d.file("text.h5"), "del.test", 1); }, "not an HDF5 file");
  expect_bad_input([&] { InputFile(d.file("missing.h5"), "del.test", 1); }, "missing");
}

BOOST_AUTO_TEST_CASE(lineage_is_checked_between_files) {
  TempDir d("io");
  const auto a = d.file("wing.h5"), b = d.file("other-wing.h5"), c = d.file("modes.h5");
  for (const auto& p : {a, b}) {
    OutputFile out(p, "del.wing", 1, prov);
    out.commit();
  }
  InputFile wing(a, "del.wing", 1), other(b, "del.wing", 1);
  {
    OutputFile out(c, "del.modes", 1, prov);
    out.add_input("wing", wing);
    out.commit();
  }
  InputFile modes(c, "del.modes", 1);
  modes.require_made_from("wing", wing);
  expect_bad_input([&] { modes.require_made_from("wing", other); }, "other-wing.h5");
}

BOOST_AUTO_TEST_CASE(appendable_history_survives_reopen) {
  TempDir d("io");
  const auto path = d.file("h.h5");
  {
    auto f = del::h5::File::create(path);
    del::h5::Appendable h(f.root(), "history", 3, 4);
    for (int i = 0; i < 10; ++i) h.append(std::vector<double>{1.0 * i, 2.0 * i, 3.0 * i});
    f.flush();
  }
  {
    auto f = del::h5::File::open_readwrite(path);
    auto h = del::h5::Appendable::open(f.root(), "history");
    BOOST_TEST(h.rows() == 10u);
    h.truncate(7);
    h.append(std::vector<double>{-1, -2, -3});
  }
  auto f = del::h5::File::open_read(path);
  del::h5::Dims dims;
  const auto v = f.root().read<double>("history", {0, 3}, &dims);
  BOOST_TEST(dims[0] == 8u);
  BOOST_TEST(v[3 * 6] == 6.0);
  BOOST_TEST(v[3 * 7 + 2] == -3.0);
}
