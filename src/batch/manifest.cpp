#include "batch/manifest.h"

#include <nlohmann/json.hpp>

#include <set>
#include <string>

#include "core/error.h"
#include "core/file_io.h"

namespace relievo {

namespace {

constexpr const char* kHeader = "model,command,options,out";

// One CSV record: its fields, and the line it starts on.
struct CsvRecord {
  std::vector<std::string> fields;
  size_t line = 0;
};

// Splits CSV text into records (RFC 4180: quoted fields may span commas, doubled quotes and line breaks;
// CRLF and LF both end a record). Blank lines are skipped.
class CsvReader {
 public:
  CsvReader(std::string_view text, const std::string& name) : text_(text), name_(name) {}

  bool next(CsvRecord* record) {
    while (pos_ < text_.size() && (text_[pos_] == '\n' || text_[pos_] == '\r')) line_ += text_[pos_++] == '\n';
    if (pos_ >= text_.size()) return false;
    record->fields.assign(1, std::string());
    record->line = line_;
    bool quoted = false, was_quoted = false;
    for (; pos_ < text_.size(); ++pos_) {
      const char c = text_[pos_];
      std::string& field = record->fields.back();
      if (quoted) {
        if (c == '"' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '"') {
          field.push_back('"');
          ++pos_;
        } else if (c == '"') {
          quoted = false;
        } else {
          line_ += c == '\n';
          field.push_back(c);
        }
      } else if (c == '"') {
        if (!field.empty() || was_quoted) fail("a quote inside an unquoted field");
        quoted = was_quoted = true;
      } else if (c == ',') {
        record->fields.emplace_back();
        was_quoted = false;
      } else if (c == '\n' || c == '\r') {
        break;
      } else {
        if (was_quoted) fail("text after a closing quote");
        field.push_back(c);
      }
      if (record->fields.back().size() > kMaxBatchField)
        fail("a field longer than " + std::to_string(kMaxBatchField) + " bytes");
    }
    if (quoted) fail("a quoted field that never closes");
    return true;
  }

 private:
  [[noreturn]] void fail(const std::string& reason) const {
    throw InputError(name_ + ":" + std::to_string(line_), reason);
  }

  std::string_view text_;
  const std::string& name_;
  size_t pos_ = 0;
  size_t line_ = 1;
};

std::string trimmed(std::string_view s) {
  const size_t a = s.find_first_not_of(" \t");
  if (a == std::string_view::npos) return {};
  return std::string(s.substr(a, s.find_last_not_of(" \t") - a + 1));
}

// Checks one job's fields; `where` is "NAME:ROW".
void check_job(const BatchJob& job, const std::string& where) {
  if (job.model.empty()) throw InputError(where, "the model is empty");
  if (job.command.empty()) throw InputError(where, "the command is empty");
  if (job.out.empty()) throw InputError(where, "the output folder is empty");
  for (const std::string& option : job.options)
    if (option == "-o" || option == "--output" || option.rfind("--output=", 0) == 0)
      throw InputError(where, "options must not name the output folder (it is the 'out' field)");
}

std::vector<BatchJob> parse_csv(std::string_view text, const std::string& name) {
  CsvReader reader(text, name);
  CsvRecord record;
  if (!reader.next(&record)) throw InputError(name, "the manifest is empty");
  std::string header;
  for (size_t i = 0; i < record.fields.size(); ++i) {
    if (i) header.push_back(',');
    header.append(trimmed(record.fields[i]));
  }
  if (header != kHeader)
    throw InputError(name + ":" + std::to_string(record.line),
                     "the header is '" + header + "'; expected '" + std::string(kHeader) + "'");
  std::vector<BatchJob> jobs;
  while (reader.next(&record)) {
    const std::string where = name + ":" + std::to_string(record.line);
    if (record.fields.size() != 4)
      throw InputError(where, std::to_string(record.fields.size()) + " fields; expected 4 (" + kHeader + ")");
    if (jobs.size() == kMaxBatchJobs) throw InputError(name, "more than " + std::to_string(kMaxBatchJobs) + " jobs");
    BatchJob job{trimmed(record.fields[0]), trimmed(record.fields[1]), split_options(record.fields[2]),
                 trimmed(record.fields[3]), record.line};
    check_job(job, where);
    jobs.push_back(std::move(job));
  }
  return jobs;
}

std::string json_text(const nlohmann::json& row, const char* key, const std::string& where) {
  const auto it = row.find(key);
  if (it == row.end() || !it->is_string()) throw InputError(where, std::string("\"") + key + "\" must be a string");
  const std::string& value = it->get_ref<const std::string&>();
  if (value.size() > kMaxBatchField)
    throw InputError(where, std::string("\"") + key + "\" is longer than " + std::to_string(kMaxBatchField) + " bytes");
  return value;
}

std::vector<BatchJob> parse_json(std::string_view text, const std::string& name) {
  nlohmann::json rows;
  try {
    rows = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(name, std::string("not valid JSON: ") + e.what());
  }
  if (!rows.is_array()) throw InputError(name, "a JSON manifest must be an array of jobs");
  if (rows.size() > kMaxBatchJobs) throw InputError(name, "more than " + std::to_string(kMaxBatchJobs) + " jobs");
  std::vector<BatchJob> jobs;
  for (size_t i = 0; i < rows.size(); ++i) {
    const std::string where = name + ":" + std::to_string(i + 1);
    const nlohmann::json& row = rows[i];
    if (!row.is_object()) throw InputError(where, "a job must be an object {model, command, options, out}");
    BatchJob job;
    job.row = i + 1;
    job.model = json_text(row, "model", where);
    job.command = json_text(row, "command", where);
    job.out = json_text(row, "out", where);
    if (const auto options = row.find("options"); options != row.end()) {
      if (options->is_string()) {
        job.options = split_options(options->get_ref<const std::string&>());
      } else if (options->is_array()) {
        for (const nlohmann::json& o : *options) {
          if (!o.is_string() || o.get_ref<const std::string&>().empty())
            throw InputError(where, "\"options\" must hold non-empty strings");
          job.options.push_back(o.get<std::string>());
        }
      } else {
        throw InputError(where, "\"options\" must be a string or an array of strings");
      }
    }
    check_job(job, where);
    jobs.push_back(std::move(job));
  }
  return jobs;
}

}  // namespace

std::vector<std::string> split_options(std::string_view text) {
  std::vector<std::string> words;
  size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && (text[i] == ' ' || text[i] == '\t' || text[i] == '\n' || text[i] == '\r')) ++i;
    const size_t start = i;
    while (i < text.size() && !(text[i] == ' ' || text[i] == '\t' || text[i] == '\n' || text[i] == '\r')) ++i;
    if (i > start) words.emplace_back(text.substr(start, i - start));
  }
  return words;
}

std::vector<BatchJob> parse_manifest(std::string_view text, const std::string& name) {
  const size_t first = text.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) throw InputError(name, "the manifest is empty");
  const bool json = text[first] == '[' || text[first] == '{';
  std::vector<BatchJob> jobs = json ? parse_json(text, name) : parse_csv(text, name);
  if (jobs.empty()) throw InputError(name, "the manifest lists no job");
  std::set<std::string> outs;
  for (const BatchJob& job : jobs) {
    std::filesystem::path normal = std::filesystem::path(job.out).lexically_normal();
    if (!normal.has_filename()) normal = normal.parent_path();  // "a/b/" and "a/b" are one folder
    const std::string out = normal.string();
    if (!outs.insert(out).second)
      throw InputError(name + ":" + std::to_string(job.row), "the output folder '" + job.out + "' is another job's too");
  }
  return jobs;
}

std::vector<BatchJob> read_manifest(const std::filesystem::path& path) {
  const std::vector<uint8_t> bytes = read_file(path);
  return parse_manifest(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), path.string());
}

}  // namespace relievo
