#include "cli/survey_inputs.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <regex>
#include <set>
#include <stdexcept>
#include <system_error>

namespace hexproof::cli {

namespace fs = std::filesystem;

bool is_mesh_file_name(const fs::path& p) {
  std::string name = p.filename().string();
  std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return std::tolower(c); });
  if (name.ends_with(".gz")) name.resize(name.size() - 3);
  for (const char* ext : {".mesh", ".vtk", ".vtu", ".ovm"}) {
    if (name.ends_with(ext) && name.size() > std::string(ext).size()) return true;
  }
  return false;
}

namespace {

bool is_under(const fs::path& p, const fs::path& folder) {
  if (folder.empty()) return false;
  std::error_code ec;
  const fs::path a = fs::weakly_canonical(p, ec);
  if (ec) return false;
  const auto [f, _] = std::mismatch(folder.begin(), folder.end(), a.begin(), a.end());
  return f == folder.end();
}

void add_folder(const fs::path& folder, const fs::path& exclude, std::set<std::string>& out) {
  std::error_code ec;
  fs::recursive_directory_iterator it(folder, fs::directory_options::skip_permission_denied, ec), end;
  if (ec) throw std::runtime_error(folder.string() + ": cannot read the folder: " + ec.message());
  for (; it != end; it.increment(ec)) {
    if (ec) break;
    if (it->is_directory(ec) && is_under(it->path(), exclude)) {
      it.disable_recursion_pending();
      continue;
    }
    if (it->is_regular_file(ec) && is_mesh_file_name(it->path())) out.insert(it->path().string());
  }
}

void add_path(const fs::path& p, const fs::path& exclude, bool from_list, std::set<std::string>& out);

void add_list(const fs::path& list, const fs::path& exclude, std::set<std::string>& out) {
  std::ifstream in(list);
  if (!in) throw std::runtime_error(list.string() + ": cannot read the list of meshes");
  std::string line;
  while (std::getline(in, line)) {
    while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back()))) line.pop_back();
    std::size_t start = 0;
    while (start < line.size() && std::isspace(static_cast<unsigned char>(line[start]))) ++start;
    line.erase(0, start);
    if (line.empty() || line[0] == '#') continue;
    const fs::path entry(line);
    add_path(entry.is_absolute() ? entry : list.parent_path() / entry, exclude, true, out);
  }
}

void add_path(const fs::path& p, const fs::path& exclude, bool from_list, std::set<std::string>& out) {
  std::error_code ec;
  const fs::path clean = p.lexically_normal();
  if (fs::is_directory(clean, ec)) {
    add_folder(clean, exclude, out);
  } else if (is_mesh_file_name(clean) || (from_list && !fs::exists(clean, ec))) {
    out.insert(clean.string());  // a missing mesh is kept: the survey records it as unreadable
  } else if (fs::exists(clean, ec)) {
    if (from_list) {
      out.insert(clean.string());  // lists do not nest: the analysis says what is wrong with it
    } else {
      add_list(clean, exclude, out);
    }
  } else {
    throw std::runtime_error(clean.string() + ": no such file or folder");
  }
}

}  // namespace

std::vector<std::string> expand_survey_paths(const std::vector<std::string>& paths, const fs::path& exclude,
                                             bool files_are_meshes) {
  std::error_code ec;
  const fs::path excluded = exclude.empty() ? fs::path() : fs::weakly_canonical(exclude, ec);
  std::set<std::string> out;
  for (const std::string& p : paths) add_path(p, excluded, files_are_meshes, out);
  return {out.begin(), out.end()};
}

namespace {

std::regex compile_group_regex(const std::string& group_regex) {
  try {
    return std::regex(group_regex, std::regex::ECMAScript);
  } catch (const std::regex_error& e) {
    throw std::runtime_error("--group '" + group_regex + "' is not a regular expression: " + e.what());
  }
}

std::string group_of(const std::string& file, const std::regex* re) {
  if (re == nullptr) {
    const fs::path parent = fs::path(file).parent_path().filename();
    return parent.empty() || parent == ".." ? "." : parent.string();
  }
  std::smatch m;
  if (!std::regex_search(file, m, *re)) return "(no match)";
  return m.size() > 1 ? m[1].str() : m[0].str();
}

}  // namespace

std::string survey_group(const std::string& file, const std::string& group_regex) {
  if (group_regex.empty()) return group_of(file, nullptr);
  const std::regex re = compile_group_regex(group_regex);
  return group_of(file, &re);
}

std::string survey_key(const std::string& file) {
  std::uint32_t hash = 2166136261u;  // FNV-1a: stable across machines and runs
  for (unsigned char c : file) hash = (hash ^ c) * 16777619u;
  const fs::path p(file);
  std::string name = p.parent_path().filename().string();
  name += (name.empty() ? "" : "__") + p.filename().string();
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '_' && c != '-') c = '_';
  }
  if (name.size() > 96) name.erase(0, name.size() - 96);
  char suffix[16];
  std::snprintf(suffix, sizeof suffix, "-%08x", hash);
  return name + suffix;
}

std::vector<SurveyMesh> survey_meshes(const std::vector<std::string>& files, const std::string& group_regex) {
  std::regex re;
  if (!group_regex.empty()) re = compile_group_regex(group_regex);
  std::vector<SurveyMesh> out;
  out.reserve(files.size());
  for (const std::string& f : files)
    out.push_back({f, group_of(f, group_regex.empty() ? nullptr : &re), survey_key(f)});
  return out;
}

}  // namespace hexproof::cli
