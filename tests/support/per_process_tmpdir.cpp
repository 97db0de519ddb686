// Every test process gets its own TMPDIR (a fresh mkdtemp directory, removed at exit). CTest runs each
// GoogleTest case as its own process, several at once (-j), and several build trees may test on one
// machine: fixed names under temp_directory_path() ("ers_test_bundle") would otherwise be written and
// deleted by two processes at the same time. Linked into every test executable by ers_add_gtest.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>

namespace {

struct PerProcessTmpdir {
    std::string dir;
    PerProcessTmpdir() {
        const char* base = std::getenv("TMPDIR");
        std::string tmpl = std::string(base && *base ? base : "/tmp") + "/ers-test-XXXXXX";
        if (mkdtemp(tmpl.data()) == nullptr) return;  // keep the inherited TMPDIR
        dir = tmpl;
        setenv("TMPDIR", dir.c_str(), 1);
    }
    ~PerProcessTmpdir() {
        if (dir.empty()) return;
        std::error_code ec;
        std::filesystem::remove_all(dir, ec);
    }
};

const PerProcessTmpdir tmpdir;

}  // namespace
