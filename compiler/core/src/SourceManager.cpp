#include "facet/compiler/SourceManager.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace facet::compiler {

SourceManager::SourceManager() = default;
SourceManager::~SourceManager() = default;

FileId SourceManager::addFile(std::string path, std::string contents) {
    auto file = std::make_unique<SourceFile>();
    file->id = FileId(m_files.size());
    file->path = std::move(path);
    file->contents = std::move(contents);
    file->base = m_nextBase;
    file->lineStarts.push_back(0);
    for (uint32_t i = 0; i < file->contents.size(); ++i)
        if (file->contents[i] == '\n') file->lineStarts.push_back(i + 1);
    // One extra position per file so a location just past the end (end of file) still belongs to it.
    m_nextBase += uint32_t(file->contents.size()) + 1;
    m_files.push_back(std::move(file));
    return m_files.back()->id;
}

namespace {
std::string normalisedPath(const std::string& path) {
    return std::filesystem::path(path).lexically_normal().generic_string();
}
}  // namespace

void SourceManager::addVirtualFile(const std::string& path, std::string contents) {
    m_virtualFiles[normalisedPath(path)] = std::move(contents);
}

bool SourceManager::fileExists(const std::string& path) const {
    if (!m_virtualFiles.empty() && m_virtualFiles.count(normalisedPath(path))) return true;
    if (!m_diskAccess) return false;
    std::error_code error;
    return std::filesystem::is_regular_file(path, error);
}

Result<FileId> SourceManager::loadFile(const std::string& path) {
    if (!m_virtualFiles.empty() || !m_diskAccess) {
        std::string key = "virtual:" + normalisedPath(path);
        auto found = m_byCanonicalPath.find(key);
        if (found != m_byCanonicalPath.end()) return found->second;
        auto file = m_virtualFiles.find(normalisedPath(path));
        if (file != m_virtualFiles.end()) {
            FileId id = addFile(path, file->second);
            m_byCanonicalPath.emplace(std::move(key), id);
            return id;
        }
        if (!m_diskAccess) return makeError("cannot open '" + path + "'");
    }
    std::error_code error;
    std::filesystem::path canonical = std::filesystem::weakly_canonical(path, error);
    std::string key = error ? path : canonical.string();
    auto found = m_byCanonicalPath.find(key);
    if (found != m_byCanonicalPath.end()) return found->second;
    std::ifstream in(path, std::ios::binary);
    if (!in) return makeError("cannot open '" + path + "'");
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) return makeError("cannot read '" + path + "'");
    FileId id = addFile(path, text.str());
    m_files[id]->fromDisk = true;
    m_byCanonicalPath.emplace(key, id);
    return id;
}

const SourceFile* SourceManager::fileOf(SourceLoc loc) const {
    if (!loc.valid() || m_files.empty()) return nullptr;
    // Files are in increasing base order: the last one starting at or before loc holds it.
    auto it = std::upper_bound(m_files.begin(), m_files.end(), loc.raw,
                               [](uint32_t raw, const std::unique_ptr<SourceFile>& f) { return raw < f->base; });
    if (it == m_files.begin()) return nullptr;
    const SourceFile* file = std::prev(it)->get();
    return loc.raw <= file->base + file->contents.size() ? file : nullptr;
}

PresumedLoc SourceManager::presume(SourceLoc loc) const {
    const SourceFile* file = fileOf(loc);
    if (!file) return {};
    uint32_t offset = loc.raw - file->base;
    auto line = std::upper_bound(file->lineStarts.begin(), file->lineStarts.end(), offset);
    uint32_t lineIndex = uint32_t(line - file->lineStarts.begin()) - 1;
    return PresumedLoc{file, lineIndex + 1, offset - file->lineStarts[lineIndex] + 1};
}

std::string_view SourceManager::lineText(SourceLoc loc) const {
    PresumedLoc p = presume(loc);
    if (!p.file) return {};
    uint32_t start = p.file->lineStarts[p.line - 1];
    uint32_t end = p.line < p.file->lineStarts.size() ? p.file->lineStarts[p.line] : uint32_t(p.file->contents.size());
    std::string_view text(p.file->contents.data() + start, end - start);
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.remove_suffix(1);
    return text;
}

std::string_view SourceManager::storeText(std::string text) {
    m_storedTexts.push_back(std::make_unique<std::string>(std::move(text)));
    return *m_storedTexts.back();
}

}  // namespace facet::compiler
