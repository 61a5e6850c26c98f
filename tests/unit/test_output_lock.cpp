// One writer per output directory: a second run into the same folder is refused while the first
// lives, a lock left by a process that is gone is taken over, a lock of another host is refused
// with the way out, and the lock goes with the OutputDirectory (commit or destruction).
#include "app/output/output_dir.hpp"
#include "model/core/error.hpp"
#include "tests/support/lock_file.hpp"
#include "tests/support/scratch_folder.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace blunt {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The id of a process that has exited and been reaped: no process has it (until the system
// hands it out again, which takes a full turn of the pid range).
long dead_pid() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  int status = 0;
  ::waitpid(child, &status, 0);
  return child;
}

class OutputLockTest : public ::testing::Test {
protected:
  const testing::ScratchFolder scratch_{"output_lock"};
  const fs::path dir_ = scratch_.path / "result";
  const fs::path lock_ = scratch_.path / "result.lock";
};

TEST_F(OutputLockTest, ASecondWriterIsRefusedWhileTheFirstHoldsTheFolder) {
  OutputDirectory first(dir_);
  first.begin();
  ASSERT_TRUE(fs::exists(lock_));
  EXPECT_NE(read_text(lock_).find("pid " + std::to_string(::getpid())), std::string::npos);
  OutputDirectory second(dir_);
  try {
    second.begin();
    ADD_FAILURE() << "the second writer was let in";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("another blunt run (process " + std::to_string(::getpid()) +
                        ") is writing this output directory"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("wait for it to finish, or choose another output directory with -o"),
              std::string::npos)
        << what;
  }
  first.commit();
  EXPECT_FALSE(fs::exists(lock_));
  EXPECT_NO_THROW(second.begin()); // the folder is free again
  second.commit();
}

TEST_F(OutputLockTest, ALockWhoseOwnerIsGoneIsTakenOver) {
  testing::write_lock_file(lock_, dead_pid());
  OutputDirectory run(dir_);
  EXPECT_NO_THROW(run.begin());
  EXPECT_TRUE(run.took_over_stale_lock());
  EXPECT_NE(read_text(lock_).find("pid " + std::to_string(::getpid())), std::string::npos);
  run.commit();
  EXPECT_FALSE(fs::exists(lock_));
}

TEST_F(OutputLockTest, AnEmptyLockFileIsStale) { // a writer that died before filling it
  std::ofstream{lock_};
  OutputDirectory run(dir_);
  EXPECT_NO_THROW(run.begin());
  EXPECT_TRUE(run.took_over_stale_lock());
}

TEST_F(OutputLockTest, ALockOfAnotherHostIsRefusedWithTheWayOut) {
  std::ofstream(lock_) << "pid 1\nhost cluster-node-17\n";
  OutputDirectory run(dir_);
  try {
    run.begin();
    ADD_FAILURE() << "a lock of another host was taken over";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("a blunt run on host 'cluster-node-17' (process 1)"), std::string::npos)
        << what;
    EXPECT_NE(what.find("delete the lock file"), std::string::npos) << what;
  }
  EXPECT_TRUE(fs::exists(lock_)); // not ours to remove
  EXPECT_FALSE(fs::exists(scratch_.path / "result.partial"));
}

// `blunt run case.toml` in a fresh checkout writes out/case with no out/ yet.
TEST_F(OutputLockTest, AFolderWhoseParentIsNotThereYetIsLockedAndMade) {
  const fs::path nested = scratch_.path / "out" / "deeper" / "case";
  OutputDirectory run(nested);
  ASSERT_NO_THROW(run.begin());
  EXPECT_TRUE(fs::exists(scratch_.path / "out" / "deeper" / "case.lock"));
  run.commit();
  EXPECT_TRUE(fs::is_directory(nested));
  EXPECT_FALSE(fs::exists(scratch_.path / "out" / "deeper" / "case.lock"));
}

TEST_F(OutputLockTest, TheLockGoesWithTheDirectoryOnAnError) {
  {
    OutputDirectory run(dir_);
    run.begin();
    ASSERT_TRUE(fs::exists(lock_));
  } // an exception between begin() and commit() destroys it the same way
  EXPECT_FALSE(fs::exists(lock_));
}

} // namespace
} // namespace blunt
