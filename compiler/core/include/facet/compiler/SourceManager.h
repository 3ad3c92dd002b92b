#pragma once
// Source files and locations. Every file the compiler reads gets a range of one global offset space, so a
// location is one 32-bit number that still knows its file, line and column. Tokens produced by macro
// expansion carry the location of the expansion site (the macro's use in the file), which keeps every
// diagnostic pointing at a line of a real file.
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "facet/common/Result.h"

namespace facet::compiler {

/// A position in some source file; 0 means "no location".
struct SourceLoc {
    uint32_t raw = 0;
    bool valid() const { return raw != 0; }
    SourceLoc advanced(uint32_t by) const { return SourceLoc{raw + by}; }
    bool operator==(const SourceLoc&) const = default;
};

/// A range of characters starting at `begin`.
struct SourceSpan {
    SourceLoc begin;
    uint32_t length = 0;
};

using FileId = uint32_t;

struct SourceFile {
    FileId id = 0;
    std::string path;      // as given (for messages)
    std::string contents;  // never changes after loading
    bool fromDisk = false; // read from the file system (not added in memory or virtual): a build dependency
    uint32_t base = 0;     // global offset of contents[0]
    std::vector<uint32_t> lineStarts;  // offsets in contents where each line starts
};

/// A location resolved to a file, line and column (both 1-based; columns count bytes).
struct PresumedLoc {
    const SourceFile* file = nullptr;
    uint32_t line = 0;
    uint32_t column = 0;
};

class SourceManager {
public:
    SourceManager();
    ~SourceManager();
    SourceManager(const SourceManager&) = delete;
    SourceManager& operator=(const SourceManager&) = delete;

    /// Adds an in-memory file (tests, command-line snippets). The path is used in messages only.
    FileId addFile(std::string path, std::string contents);
    /// Reads a file from disk once; later calls with the same canonical path return the same id. A file
    /// registered with addVirtualFile under this path is served from memory instead.
    Result<FileId> loadFile(const std::string& path);
    /// An in-memory file system in front of the disk (tests, the fuzzer): `path` (lexically normalised) is
    /// found by fileExists and loadFile with these contents, read once like a file on disk.
    void addVirtualFile(const std::string& path, std::string contents);
    /// Off: only virtual files exist; loadFile and fileExists never touch the disk.
    void setDiskAccess(bool allowed) { m_diskAccess = allowed; }
    /// Whether loadFile would find a regular file at `path` (virtual or, with disk access, on disk).
    bool fileExists(const std::string& path) const;
    const SourceFile& file(FileId id) const { return *m_files[id]; }
    size_t fileCount() const { return m_files.size(); }

    SourceLoc locationOf(FileId id, uint32_t offset) const { return SourceLoc{m_files[id]->base + offset}; }
    /// The file holding a location (nullptr for an invalid one).
    const SourceFile* fileOf(SourceLoc loc) const;
    PresumedLoc presume(SourceLoc loc) const;
    /// The text of the line holding `loc`, without its line break.
    std::string_view lineText(SourceLoc loc) const;

    /// Keeps text that belongs to no file (pasted or stringized tokens) alive as long as the manager;
    /// the returned view stays valid.
    std::string_view storeText(std::string text);

private:
    std::vector<std::unique_ptr<SourceFile>> m_files;
    std::unordered_map<std::string, FileId> m_byCanonicalPath;
    std::vector<std::unique_ptr<std::string>> m_storedTexts;
    std::unordered_map<std::string, std::string> m_virtualFiles;  // normalised path -> contents
    bool m_diskAccess = true;
    uint32_t m_nextBase = 1;  // 0 stays "no location"
};

}  // namespace facet::compiler
