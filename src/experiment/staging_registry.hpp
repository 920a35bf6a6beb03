#pragma once
// The process's live staging directories (staging_dir.hpp), so a SIGINT/SIGTERM/SIGHUP can remove
// them before the process dies. Internal to staging_dir.cpp and staging_cleanup.cpp.
#include <filesystem>
#include <mutex>

namespace armbench::experiment::detail {

/// Held while a staging directory is published or removed, so a signal never removes a path that
/// is being renamed at the same instant.
std::mutex& staging_registry_mutex();
/// Both expect staging_registry_mutex() to be held by the caller.
void register_staging_dir(const std::filesystem::path& dir);
void unregister_staging_dir(const std::filesystem::path& dir);

}  // namespace armbench::experiment::detail
