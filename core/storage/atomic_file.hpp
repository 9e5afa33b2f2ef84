#pragma once
// Writing a file all or nothing: the bytes go to a temporary file in the target's folder (so that the
// rename is atomic), which is synced to disk and renamed over the target, and the folder is synced. A
// full disk, an error or a kill before commit() leave the previous file as it was; the destructor removes
// an uncommitted temporary. Every file Posicast writes outside its session library goes through this.

#include <fstream>
#include <string>

namespace posicast::storage {

class AtomicFile {
public:
    // Creates the temporary file; throws std::runtime_error naming the target and the reason.
    explicit AtomicFile(const std::string& targetPath);
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    std::ostream& stream() { return m_out; }
    const std::string& targetPath() const { return m_target; }
    const std::string& temporaryPath() const { return m_temporary; }

    // Flushes, syncs and renames over the target. Throws std::runtime_error naming the target (disk full,
    // I/O error); the target is then untouched and the temporary removed.
    void commit();

private:
    std::string m_target;
    std::string m_temporary;
    std::ofstream m_out;
    bool m_committed = false;
};

} // namespace posicast::storage
