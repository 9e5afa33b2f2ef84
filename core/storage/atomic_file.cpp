#include "core/storage/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <vector>

namespace posicast::storage {

namespace {
std::string folderOf(const std::string& path)
{
    const std::filesystem::path p(path);
    return p.has_parent_path() ? p.parent_path().string() : std::string(".");
}

[[noreturn]] void fail(const std::string& target, const std::string& what, int error)
{
    throw std::runtime_error("cannot write '" + target + "': " + what + (error ? std::string(" (") + std::strerror(error) + ")" : std::string()));
}

bool syncPath(const std::string& path, int flags)
{
    const int fd = ::open(path.c_str(), flags | O_CLOEXEC);
    if (fd < 0)
        return false;
    const bool ok = ::fsync(fd) == 0;
    return ::close(fd) == 0 && ok;
}
} // namespace

AtomicFile::AtomicFile(const std::string& targetPath) : m_target(targetPath)
{
    if (std::filesystem::is_directory(targetPath))
        fail(targetPath, "it is a folder", 0);
    const std::string name = std::filesystem::path(targetPath).filename().string();
    std::string pattern = (std::filesystem::path(folderOf(targetPath)) / ("." + name + ".XXXXXX")).string();
    std::vector<char> buffer(pattern.begin(), pattern.end());
    buffer.push_back('\0');
    const int fd = ::mkstemp(buffer.data());
    if (fd < 0)
        fail(targetPath, "cannot create a temporary file in '" + folderOf(targetPath) + "'", errno);
    // mkstemp makes the file 0600; give it what a new file would get (0666 less the umask).
    const mode_t mask = ::umask(0);
    ::umask(mask);
    ::fchmod(fd, 0666 & ~mask);
    ::close(fd);
    m_temporary = buffer.data();
    m_out.open(m_temporary, std::ios::binary | std::ios::trunc);
    if (!m_out) {
        std::remove(m_temporary.c_str());
        fail(targetPath, "cannot open the temporary file '" + m_temporary + "'", errno);
    }
}

AtomicFile::~AtomicFile()
{
    if (!m_committed) {
        m_out.close();
        std::remove(m_temporary.c_str());
    }
}

void AtomicFile::commit()
{
    m_out.flush();
    const bool written = static_cast<bool>(m_out);
    m_out.close();
    if (!written || !m_out)
        fail(m_target, "writing failed (disk full?); the previous file is unchanged", errno);
    if (!syncPath(m_temporary, O_RDONLY))
        fail(m_target, "syncing to disk failed; the previous file is unchanged", errno);
    if (::rename(m_temporary.c_str(), m_target.c_str()) != 0)
        fail(m_target, "renaming the temporary file failed; the previous file is unchanged", errno);
    m_committed = true;
    // The rename itself is durable once the folder is synced (best effort: some filesystems refuse).
    syncPath(folderOf(m_target), O_RDONLY | O_DIRECTORY);
}

} // namespace posicast::storage
