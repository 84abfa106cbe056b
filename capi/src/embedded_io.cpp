#include "embedded_io.h"

#include <filesystem>
#include <system_error>

#include "mcl/engine/part_file.h"

namespace mcl::capi {

CallbackFiles::Answer CallbackFiles::read(mcl_file_kind kind, const std::string& path, std::string& bytes) {
  if (!read_) return Answer::Disk;
  mcl_file_contents contents;
  mcl_read_result result;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    result = read_(userData_, kind, path.c_str(), &contents);
  }
  switch (result) {
    case MCL_READ_OK:
      bytes = std::move(contents.bytes);
      return Answer::Bytes;
    case MCL_READ_FROM_DISK: return Answer::Disk;
    case MCL_READ_NOT_FOUND:
    case MCL_READ_RESULT_FORCE_32BIT: break;
  }
  return Answer::NotFound;  // MCL_READ_NOT_FOUND, and any value mcl.h does not define
}

std::optional<std::string> RulesLoader::read(const std::string& path) {
  if (path == rootPath_) return rootText_;
  std::string bytes;
  switch (files_.read(MCL_FILE_RULES, path, bytes)) {
    case CallbackFiles::Answer::Bytes: return bytes;
    case CallbackFiles::Answer::NotFound: return std::nullopt;
    case CallbackFiles::Answer::Disk: break;
  }
  return disk_.read(path);
}

std::optional<std::string> readRoot(CallbackFiles& files, const std::string& path) {
  std::string bytes;
  switch (files.read(MCL_FILE_RULES, path, bytes)) {
    case CallbackFiles::Answer::Bytes: return bytes;
    case CallbackFiles::Answer::NotFound: return std::nullopt;
    case CallbackFiles::Answer::Disk: break;
  }
  return FileSystemLoader().read(path);
}

std::shared_ptr<const EmbeddedParts::Entry> EmbeddedParts::entry(const std::string& path) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto found = entries_.find(path);
    if (found != entries_.end()) return found->second;
  }
  auto fresh = std::make_shared<Entry>();
  std::string bytes;
  switch (files_.read(MCL_FILE_PART, path, bytes)) {
    case CallbackFiles::Answer::Disk: fresh->fromDisk = true; break;
    case CallbackFiles::Answer::NotFound:
      fresh->error.path = path;
      fresh->error.message = "no such file";
      fresh->error.notFound = true;
      fresh->info = std::make_shared<ModelInfo>(engine::describeLoadError(path, fresh->error));
      break;
    case CallbackFiles::Answer::Bytes:
      if (auto loaded = engine::loadPartBytes(bytes, path, fresh->error)) {
        fresh->info = std::make_shared<ModelInfo>(engine::describePart(*loaded));
        fresh->part = std::move(loaded);
      } else {
        fresh->info = std::make_shared<ModelInfo>(engine::describeLoadError(path, fresh->error));
      }
      break;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  return entries_.emplace(path, std::move(fresh)).first->second;
}

std::shared_ptr<const ModelInfo> EmbeddedParts::describe(const std::string& path) {
  try {
    const auto found = entry(path);
    return found->fromDisk ? disk_.describe(path) : found->info;
  } catch (const std::exception& e) {  // out of memory: still an answer, as PartCache gives one
    auto info = std::make_shared<ModelInfo>();
    info->path = path;
    info->status = ModelInfo::Status::Unreadable;
    info->error = e.what();
    return info;
  }
}

std::vector<std::string> EmbeddedParts::candidates(const std::string& extensionless) const {
  return engine::partFileCandidates(extensionless);
}

std::string EmbeddedParts::locate(const std::string& extensionless) {
  const std::vector<std::string> files = candidates(extensionless);
  for (const std::string& file : files) {
    const auto found = entry(file);
    if (!found->fromDisk) {
      if (found->part || !found->error.notFound) return file;  // the callback's, loaded or broken
      continue;
    }
    std::error_code error;
    if (std::filesystem::is_regular_file(file, error)) return file;
  }
  return files.front();
}

engine::PartSource EmbeddedParts::source() {
  return [this](const std::string& path, std::string& error) -> std::shared_ptr<const engine::Part> {
    const auto found = entry(path);
    if (found->fromDisk) return engine::partSource(disk_)(path, error);
    if (!found->part) error = found->error.format();
    return found->part;
  };
}

}  // namespace mcl::capi
