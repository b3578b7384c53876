// What readFile accepts (issue 16): /dev/zero as a CSV read without end and a
// FIFO blocked. Regular files only (symlinks to them are fine), and no more
// than a size limit.
#include <gtest/gtest.h>

#include <filesystem>

#include <sys/stat.h>

#include "core/AtomicFile.h"
#include "core/CurveCsv.h"
#include "core/Error.h"

using namespace petiolab;
namespace fs = std::filesystem;

namespace {

fs::path tempDir(const std::string& name) {
    const fs::path d = fs::path(PETIOLAB_BINARY_DIR) / "test-tmp" / "core" / name;
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

TEST(RegularFiles, DevicesFifosAndFoldersAreRefused) {
    const fs::path d = tempDir("regular");
    EXPECT_NE(errorOf([] { readCurveCsv("/dev/zero", TestKind::Torsion); }).find("not a regular file"), std::string::npos);
    ASSERT_EQ(mkfifo((d / "pipe.csv").c_str(), 0600), 0);
    const std::string fifo = errorOf([&] { readCurveCsv(d / "pipe.csv", TestKind::Torsion); });
    EXPECT_NE(fifo.find("pipe.csv"), std::string::npos) << fifo;
    EXPECT_NE(fifo.find("not a regular file"), std::string::npos) << fifo;
    EXPECT_NE(errorOf([&] { readFile(d); }).find("found a folder"), std::string::npos);
    // A symlink to a regular file is read.
    writeFileAtomically(d / "real.txt", "abc");
    fs::create_symlink(d / "real.txt", d / "link.txt");
    EXPECT_EQ(readFile(d / "link.txt"), "abc");
}

TEST(RegularFiles, SizeLimit) {
    const fs::path d = tempDir("size");
    writeFileAtomically(d / "big.csv", std::string(5000, 'x'));
    const std::string e = errorOf([&] { readFile(d / "big.csv", 4096); });
    EXPECT_NE(e.find("over the limit"), std::string::npos) << e;
    EXPECT_EQ(readFile(d / "big.csv", 5000).size(), 5000u);
    EXPECT_EQ(kMaxTextFileBytes, 256ull << 20);
}

}  // namespace
