// The meshes a survey covers: PATH arguments expanded (a mesh file, a folder searched
// recursively for every readable mesh format, or a list file of paths), each with its group
// (the parent folder's name, or the match of --group REGEX) and the key naming its result
// files under DIR/meshes/.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace hexproof::cli {

struct SurveyMesh {
  std::string file;   // the path as found (relative paths stay relative), for the tables
  std::string group;  // parent folder name, or the --group match
  std::string key;    // file-name-safe and unique: "<parent>__<name>-<hash of file>"
};

// Whether the name ends in a format hexproof reads: .mesh, .vtk, .vtu, .ovm, each optionally
// .gz (the binary .ovmb, which the OVM reader refuses, is not one).
bool is_mesh_file_name(const std::filesystem::path& p);

// Expands `paths`: a folder gives every mesh file below it (sorted, following no links into
// loops, skipping `exclude` and everything under it: the survey's own output folder); a mesh
// file is taken as it is; any other file is a list of paths, one per line (blank lines and
// lines starting with '#' skipped; relative entries are relative to the list's folder; an entry
// may be a folder, searched as above). Entries that do not exist are kept, so that they are
// recorded as unreadable. With `files_are_meshes` every file PATH is a mesh, whatever its name
// (the per-mesh commands of --emit). Duplicates are dropped; the result is sorted by file.
// Throws std::runtime_error naming a PATH that does not exist or a list that cannot be read.
std::vector<std::string> expand_survey_paths(const std::vector<std::string>& paths,
                                             const std::filesystem::path& exclude, bool files_are_meshes = false);

// The group of `file`: with an empty `group_regex`, the name of its parent folder ("." when it
// has none); otherwise the first capture group of the first match of the regex in the path
// (or the whole match when the regex has no group), "(no match)" when it does not match.
// Throws std::runtime_error for a regex that does not compile.
std::string survey_group(const std::string& file, const std::string& group_regex);

// The key of `file` (see SurveyMesh).
std::string survey_key(const std::string& file);

std::vector<SurveyMesh> survey_meshes(const std::vector<std::string>& files, const std::string& group_regex);

}  // namespace hexproof::cli
