// POSIX file reading and atomic saving: every system call checked, errno turned into a message.
#include "io/file_io.h"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <random>
#include <sys/stat.h>
#include <unistd.h>

namespace curvedit::io {
namespace {

namespace fs = std::filesystem;

std::string errnoText(int err) { return std::strerror(err); }

/// Closes a descriptor on every path out of a function.
class FileDescriptor {
public:
    explicit FileDescriptor(int fd) : m_fd(fd) {}
    FileDescriptor(const FileDescriptor&) = delete;
    FileDescriptor& operator=(const FileDescriptor&) = delete;
    ~FileDescriptor() {
        if (m_fd >= 0) ::close(m_fd);
    }
    int get() const { return m_fd; }
    /// Closes now and reports the error: close() can be where a deferred write error shows up.
    int closeNow() {
        const int fd = m_fd;
        m_fd = -1;
        return ::close(fd) == 0 ? 0 : errno;
    }

private:
    int m_fd;
};

/// Writes all of data, retrying on EINTR and short writes; returns 0 or an errno value.
int writeAll(int fd, std::string_view data) {
    while (!data.empty()) {
        const ssize_t n = ::write(fd, data.data(), data.size());
        if (n < 0) {
            if (errno == EINTR) continue;
            return errno;
        }
        data.remove_prefix(static_cast<std::size_t>(n));
    }
    return 0;
}

std::string randomSuffix() {
    // Unique among processes (pid) and threads (counter); random against stale leftovers.
    static std::atomic<unsigned> counter{0};
    std::random_device device;
    const unsigned value = device() ^ (static_cast<unsigned>(::getpid()) << 12) ^ counter.fetch_add(1);
    char buffer[16];
    std::snprintf(buffer, sizeof buffer, "%06x", value & 0xffffffu);
    return buffer;
}

}  // namespace

std::string formatSize(std::uintmax_t bytes) {
    char buffer[64];
    if (bytes < 1024) {
        std::snprintf(buffer, sizeof buffer, "%ju bytes", bytes);
    } else if (bytes < 1024u * 1024u) {
        std::snprintf(buffer, sizeof buffer, "%.1f KiB", static_cast<double>(bytes) / 1024.0);
    } else {
        std::snprintf(buffer, sizeof buffer, "%.1f MiB", static_cast<double>(bytes) / (1024.0 * 1024.0));
    }
    return buffer;
}

core::Result<std::string> readFileLimited(const fs::path& path, std::uintmax_t maxBytes) {
    const std::string name = path.string();
    // O_NONBLOCK: opening a FIFO for reading would otherwise wait for a writer forever.
    FileDescriptor fd(::open(name.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK));
    if (fd.get() < 0) return core::makeError(name + ": " + errnoText(errno));
    struct stat st {};
    if (::fstat(fd.get(), &st) != 0) return core::makeError(name + ": " + errnoText(errno));
    if (S_ISDIR(st.st_mode)) return core::makeError(name + ": is a directory, not a file");
    if (!S_ISREG(st.st_mode)) return core::makeError(name + ": is not a regular file");
    const auto size = static_cast<std::uintmax_t>(st.st_size);
    if (size > maxBytes)
        return core::makeError(name + ": the file is " + formatSize(size) + ", over the limit of " +
                               formatSize(maxBytes));
    std::string content;
    content.resize(static_cast<std::size_t>(size));
    std::size_t done = 0;
    for (;;) {
        if (done == content.size()) {
            // The file may have grown since fstat: keep reading, still within the limit.
            if (content.size() >= maxBytes + 1) break;
            content.resize(std::min<std::uintmax_t>(content.size() + 65536, maxBytes + 1));
        }
        const ssize_t n = ::read(fd.get(), content.data() + done, content.size() - done);
        if (n < 0) {
            if (errno == EINTR) continue;
            return core::makeError(name + ": " + errnoText(errno));
        }
        if (n == 0) break;
        done += static_cast<std::size_t>(n);
    }
    content.resize(done);
    if (done > maxBytes)
        return core::makeError(name + ": the file is over the limit of " + formatSize(maxBytes));
    return content;
}

core::Status writeFileAtomically(const fs::path& requested, std::string_view content) {
    std::error_code ec;
    fs::path path = requested;
    // Follow a symbolic link so that the link stays and its target gets the new content.
    if (fs::is_symlink(fs::symlink_status(requested, ec))) {
        const fs::path target = fs::canonical(requested, ec);
        if (!ec) path = target;
    }
    const std::string name = requested.string();
    // Where there was no file, "the old file is unchanged" would promise one that never was.
    const bool existed = fs::exists(path, ec);
    const auto fail = [&](const std::string& why) {
        return core::makeError("cannot save " + name + ": " + why +
                               (existed ? "; the old file is unchanged" : "; nothing was written"));
    };
    const fs::path folder = path.has_parent_path() ? path.parent_path() : fs::path(".");
    const std::string base = path.filename().string();
    if (base.empty() || base == "." || base == "..") return fail("not a file name");

    struct stat old {};
    const bool hadOld = ::stat(path.c_str(), &old) == 0;
    if (hadOld && S_ISDIR(old.st_mode)) return fail("it is a directory");

    // A hidden temp name in the same folder: rename() is atomic only within one file system.
    std::string tempName;
    int rawFd = -1;
    for (int attempt = 0; attempt < 16 && rawFd < 0; ++attempt) {
        tempName = (folder / ("." + base + ".tmp-" + randomSuffix())).string();
        rawFd = ::open(tempName.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (rawFd < 0 && errno != EEXIST) break;
    }
    if (rawFd < 0) return fail(errnoText(errno) + " (creating a temporary file in " + folder.string() + ")");
    FileDescriptor fd(rawFd);
    const auto failAndRemove = [&](int err, const char* step) {
        ::unlink(tempName.c_str());
        return fail(errnoText(err) + " (" + step + " " + tempName + ")");
    };
    if (hadOld) {
        // Keep the permissions the user gave the old file (else: 0666 less the umask, from open).
        if (::fchmod(fd.get(), old.st_mode & 07777) != 0) return failAndRemove(errno, "setting permissions of");
    }
    if (const int err = writeAll(fd.get(), content)) return failAndRemove(err, "writing");
    if (::fsync(fd.get()) != 0) return failAndRemove(errno, "flushing");
    if (const int err = fd.closeNow()) return failAndRemove(err, "closing");
    if (::rename(tempName.c_str(), path.c_str()) != 0) return failAndRemove(errno, "renaming");

    // The rename lives in the folder: flush it so the new name survives a power loss. The file
    // is saved either way by now, so a folder that cannot be fsync'ed (some file systems) is fine.
    FileDescriptor dir(::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
    if (dir.get() >= 0) ::fsync(dir.get());
    return core::Ok{};
}

core::Status ensurePrivateFolderFor(const std::filesystem::path& file) {
    if (!file.has_parent_path()) return core::Ok{};
    std::error_code ec;
    const std::filesystem::path folder = file.parent_path();
    if (std::filesystem::exists(folder, ec)) return core::Ok{};
    std::filesystem::create_directories(folder, ec);
    if (ec) return core::makeError("creating " + folder.string() + ": " + ec.message());
    std::filesystem::permissions(folder, std::filesystem::perms::owner_all, ec);
    return core::Ok{};
}

}  // namespace curvedit::io
