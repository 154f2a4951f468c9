#include "cli/cli_args.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <string>

#include "cli/usage_text.h"
#include "serve/lan_address.h"

namespace jcf::cli {

std::optional<ReportFormat> reportFormatOf(const std::string& path) {
  auto endsWith = [&](std::string_view suffix) {
    return path.size() > suffix.size() &&
           path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  if (endsWith(".json")) return ReportFormat::Json;
  if (endsWith(".md")) return ReportFormat::Markdown;
  return std::nullopt;
}

namespace {

constexpr int kMaxJobs = 256;
constexpr std::uint64_t kMaxCacheMegabytes = 1 << 20;  // 1 TiB

bool parseMegabytes(const std::string& text, std::uint64_t& megabytes) {
  if (text.empty() || text.size() > 7 || text.find_first_not_of("0123456789") != std::string::npos)
    return false;
  megabytes = std::stoull(text);
  return megabytes >= 1 && megabytes <= kMaxCacheMegabytes;
}

bool parseJobs(const std::string& text, int& jobs) {
  if (text.empty() || text.size() > 3 || text.find_first_not_of("0123456789") != std::string::npos)
    return false;
  jobs = std::stoi(text);
  return jobs >= 1 && jobs <= kMaxJobs;
}

// An option read as text, so that a wrong value gets the option's own message (CLI11's
// conversions would say only "could not convert").
struct TextOption {
  std::string value;
  CLI::Option* option = nullptr;
  bool given() const { return option->count() > 0; }
};

TextOption& addText(CLI::App& app, const std::string& names, TextOption& into) {
  into.option = app.add_option(names, into.value);
  return into;
}

// Repeatable, one value per occurrence: "--report a.json b.md" leaves b.md a file.
void addRepeatable(CLI::App& app, const std::string& name, std::vector<std::string>& into) {
  app.add_option(name, into)
      ->expected(1)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

// What compile and serve share: the variant cache and the thread count.
struct CacheAndJobs {
  TextOption cacheDir, cacheSize, jobs;
  bool noCache = false;

  void add(CLI::App& app) {
    addText(app, "--cache-dir", cacheDir);
    addText(app, "--cache-size", cacheSize);
    addText(app, "-j,--jobs", jobs);
    app.add_flag("--no-cache", noCache);
  }
  // "" or the usage error.
  std::string read(std::string& directory, bool& disabled, std::uint64_t& megabytes,
                   int& threads) const {
    if (cacheDir.given() && cacheDir.value.empty())
      // "" is how the options say "the default": refused rather than silently meaning it.
      return "--cache-dir needs a directory name, got ''; leave the option out for the default "
             "cache, or give --no-cache";
    if (noCache && cacheDir.given())
      return "--no-cache and --cache-dir contradict each other: give one";
    if (cacheSize.given() && !parseMegabytes(cacheSize.value, megabytes))
      return "--cache-size takes megabytes from 1 to " + std::to_string(kMaxCacheMegabytes) +
             ", got '" + cacheSize.value + "'";
    if (jobs.given() && !parseJobs(jobs.value, threads))
      return "-j takes a number of threads from 1 to " + std::to_string(kMaxJobs) + ", got '" +
             jobs.value + "'";
    directory = cacheDir.value;
    disabled = noCache;
    return {};
  }
};

class CheckCommand {
 public:
  CheckCommand(CLI::App& app, CheckOptions& o) : o_(o) {
    app.add_flag("--json", o.json);
    app.add_flag("--summary", o.summary);
    app.add_flag("--warnings-as-errors", o.warningsAsErrors);
    app.add_option("FILE", o.files);
  }
  std::string finish() const {
    return o_.files.empty() ? "check needs at least one FILE (- reads standard input)" : "";
  }

 private:
  CheckOptions& o_;
};

class CompileCommand {
 public:
  CompileCommand(CLI::App& app, CompileOptions& o) : o_(o) {
    app.add_option("-o,--output", o.output);
    app.add_option("--profile", o.profile);
    addRepeatable(app, "--report", o.reports);
    app.add_option("--depfile", o.depfile);
    app.add_flag("--quiet", o.quiet);
    app.add_flag("--verbose", o.verbose);
    app.add_flag("--json", o.json);
    app.add_flag("--warnings-as-errors", o.warningsAsErrors);
    addText(app, "--backend", backend_);
    addText(app, "--backend-timeout", timeout_);
    cache_.add(app);
    app.add_option("CONFIG", o.configs);
  }

  std::string finish() {
    if (o_.configs.empty() || o_.output.empty())
      return "compile needs CONFIG and -o OUT.bundle (or CONFIG... and -o DIR)";
    if (std::string e = cache_.read(o_.cacheDir, o_.noCache, o_.cacheMaxMegabytes, o_.jobs);
        !e.empty())
      return e;
    for (const auto& report : o_.reports)
      if (!reportFormatOf(report))
        return "--report " + report + ": the file name must end in .json or .md";
    if (backend_.given())
      if (std::string e = readBackend(); !e.empty()) return e;
    if (timeout_.given()) {
      const std::string& v = timeout_.value;
      if (v.empty() || v.size() > 4 || v.find_first_not_of("0123456789") != std::string::npos ||
          std::stoi(v) < 1 || std::stoi(v) > 3600)
        return "--backend-timeout takes seconds from 1 to 3600, got '" + v + "'";
      o_.backendTimeoutSeconds = std::stoi(v);
    }
    return {};
  }

 private:
  // mesa-valhall or mesa-valhall=PATH.
  std::string readBackend() {
    const std::string& value = backend_.value;
    const std::size_t equals = value.find('=');
    if (value.substr(0, equals) != "mesa-valhall")
      return "--backend takes mesa-valhall or mesa-valhall=PATH, got '" + value + "'";
    o_.backend = "mesa-valhall";
    if (equals == std::string::npos) return {};
    o_.backendTool = value.substr(equals + 1);
    return o_.backendTool.empty() ? "--backend mesa-valhall=PATH needs a PATH after '='" : "";
  }

  CompileOptions& o_;
  TextOption backend_, timeout_;
  CacheAndJobs cache_;
};

class InspectCommand {
 public:
  InspectCommand(CLI::App& app, InspectOptions& o) : o_(o) {
    app.add_flag("--json", o.json);
    app.add_option("--source", o.sourceOf);
    app.add_option("BUNDLE", bundles_);
  }
  std::string finish() {
    if (bundles_.empty()) return "inspect needs a BUNDLE";
    if (bundles_.size() > 1) return "inspect takes one BUNDLE";
    o_.bundle = bundles_[0];
    return {};
  }

 private:
  InspectOptions& o_;
  std::vector<std::string> bundles_;
};

class ServeCommand {
 public:
  ServeCommand(CLI::App& app, serve::ServeOptions& o) : o_(o) {
    addRepeatable(app, "--molecule", o.molecules);
    addText(app, "--port", port_);
    app.add_option("--profile", o.profile);
    app.add_option("--web-root", o.webRoot);
    app.add_flag("--lan", o.lan);
    addText(app, "--bind", bind_);
    addText(app, "--host", host_);
    app.add_option("--record", o.recordFile);
    cache_.add(app);
    app.add_option("CONFIG", o.configs);
  }

  std::string finish() {
    if (host_.given())
      return "jcfc serve binds 127.0.0.1 only, refusing --host " + host_.value +
             ": the preview hands your files to whoever can connect. For a phone on the same "
             "network use --lan (a token guards every request; --bind ADDR picks the address); "
             "from another machine, forward the port (ssh -L 8000:127.0.0.1:8000 HOST)";
    if (bind_.given()) {
      if (!serve::isIpv4Address(bind_.value) || bind_.value == "0.0.0.0")
        return "--bind takes one IPv4 address of this machine (for example 192.168.1.20), got '" +
               bind_.value +
               "': jcfc serve binds 127.0.0.1 only, or with --lan one address and a token "
               "(every interface, 0.0.0.0, is refused)";
      o_.lan = true;
      o_.bindAddress = bind_.value;
    }
    if (port_.given()) {
      const std::string& v = port_.value;
      if (v.empty() || v.size() > 5 || v.find_first_not_of("0123456789") != std::string::npos ||
          std::stoi(v) > 65535)
        return "--port takes 0 (any free port) to 65535, got '" + v + "'";
      o_.port = std::stoi(v);
    }
    if (std::string e =
            cache_.read(o_.cache.directory, o_.cache.disabled, o_.cache.maxMegabytes, o_.jobs);
        !e.empty())
      return e;
    return o_.configs.empty() ? "serve needs at least one CONFIG" : "";
  }

 private:
  serve::ServeOptions& o_;
  TextOption port_, bind_, host_;
  CacheAndJobs cache_;
};

// The command's own options on a CLI11 app, parsed, then checked; "" or the usage error.
template <typename Command, typename Options>
std::string parseCommand(const std::string& name, std::vector<std::string> arguments,
                         Options& options, bool& help) {
  CLI::App app{"jcfc " + name};
  app.set_help_flag();  // our own text (usage_text.cpp), not CLI11's
  app.add_flag("-h,--help", help);
  Command command(app, options);
  std::reverse(arguments.begin(), arguments.end());  // CLI11 takes them last first
  try {
    app.parse(arguments);
  } catch (const CLI::ParseError& e) {
    return name + ": " + e.what();
  }
  return help ? "" : command.finish();
}

}  // namespace

ArgsResult parseArgs(const std::vector<std::string>& argv) {
  ArgsResult result;
  if (argv.empty()) {
    result.error = "no command given";
    return result;
  }
  const std::string& first = argv[0];
  Args args;
  if (first == "--help" || first == "-h" || first == "help") {
    args.command = Command::Help;
    if (first == "help" && argv.size() > 1) {
      if (!isCommand(argv[1])) {
        result.error = "help: unknown command '" + argv[1] + "'";
        return result;
      }
      args.helpFor = argv[1];
    }
    result.args = args;
    return result;
  }
  if (first == "--version") {
    args.command = Command::Version;
    result.args = args;
    return result;
  }
  const std::vector<std::string> rest(argv.begin() + 1, argv.end());
  bool help = false;
  if (first == "check") {
    args.command = Command::Check;
    result.error = parseCommand<CheckCommand>(first, rest, args.check, help);
  } else if (first == "compile") {
    args.command = Command::Compile;
    result.error = parseCommand<CompileCommand>(first, rest, args.compile, help);
  } else if (first == "inspect") {
    args.command = Command::Inspect;
    result.error = parseCommand<InspectCommand>(first, rest, args.inspect, help);
  } else if (first == "serve") {
    args.command = Command::Serve;
    result.error = parseCommand<ServeCommand>(first, rest, args.serve, help);
  } else {
    result.error = "unknown command '" + first + "'";
  }
  if (!result.error.empty()) return result;
  if (help) {
    args.helpFor = first;
    args.command = Command::Help;
  }
  result.args = args;
  return result;
}

}  // namespace jcf::cli
