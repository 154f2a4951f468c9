#include "cli/cli_args.h"

#include <string>

#include "serve/lan_address.h"

namespace jcf::cli {

using serve::isIpv4Address;

std::optional<ReportFormat> reportFormatOf(const std::string& path) {
  auto endsWith = [&](std::string_view suffix) {
    return path.size() > suffix.size() &&
           path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  if (endsWith(".json")) return ReportFormat::Json;
  if (endsWith(".md")) return ReportFormat::Markdown;
  return std::nullopt;
}

std::string usageText() {
  return R"(jcfc - the JCF shader-permutation compiler

Usage:
  jcfc check [--json] [--summary] [--warnings-as-errors] FILE...
  jcfc compile CONFIG -o OUT.bundle [--profile NAME|FILE] [--report FILE.json|FILE.md]... [-j N]
               [--cache-dir DIR | --no-cache] [--cache-size MB] [--verbose] [--warnings-as-errors]
               [--backend mesa-valhall[=PATH]] [--backend-timeout S]
  jcfc compile CONFIG... -o DIR [options as above]
  jcfc inspect [--json] [--source PROGRAM] BUNDLE
  jcfc serve CONFIG... [--molecule FILE]... [--port P] [--lan [--bind ADDR]] [--record FILE]
             [--profile NAME|FILE] [--web-root DIR] [-j N] [--cache-dir DIR | --no-cache]
             [--cache-size MB]
  jcfc --help | help
  jcfc --version

Commands:
  check     Parse and validate JSON config files (JCF). Prints every problem at once as
            FILE:LINE:COLUMN: error|warning: /json/pointer: what is wrong
            FILE:LINE:COLUMN: note: how to fix it
            --json                 print {"files": [{"file", "valid", "diagnostics": [...]}]}
                                   instead (the format is documented in docs/jcf.md)
            --summary              for each valid file, print what it configures with every
                                   default filled in (text; with --json, the full model)
            --warnings-as-errors   a file with warnings is invalid
  compile   Validate CONFIG, plan the frame (only the passes, targets and programs it needs),
            specialize the uber-shaders into GLSL ES 3.00 variants, drop what the
            specialized programs no longer read, prove the bundle runs on ES 3.0, cost every
            program against a mobile budget profile and print the table (docs/budget.md).
            Prints the passes, programs and what was skipped. Within budget it writes the
            bundle (docs/bundle.md), atomically. Over budget it names the variant, the limit,
            the amount over and the JCF change that fixes it, writes the --report files and
            exits 1 without writing the bundle. On any error no bundle is left behind.
            -o OUT.bundle          where to write the bundle (required); like every output,
                                   never an input, a directory or a device (exit 2)
            -o DIR                 with several CONFIGs: DIR/STEM.bundle for each (STEM: the
                                   file name without .json), reports DIR/STEM.report.EXT;
                                   one process, one variant cache, exit 1 if any fails
            --profile NAME|FILE    budget profile: low-end, mid-range (default), es3-minimum
                                   (configs/budgets/NAME.json) or a profile file
            --report FILE.json|.md also write the budget report there (repeatable)
            --quiet                print only the budget table
            --warnings-as-errors   a JCF with warnings is an error: no bundle (exit 1)
            -j N, --jobs N         compile on N threads (default: one per hardware thread);
                                   the bundle and reports are byte-identical for every N
            --cache-dir DIR        the variant cache (default $XDG_CACHE_HOME/jcfc, else
                                   ~/.cache/jcfc): compiled programs are reused from it by
                                   content, across runs and concurrent jcfc processes
            --no-cache             neither read nor write the variant cache
            --cache-size MB        evict least recently used entries beyond MB (default 512)
            --verbose              say which programs came from the cache, and its totals
            --backend mesa-valhall[=PATH]
                                   also compile every program with Mesa's Mali compiler
                                   (bifrost_compiler, scripts/build-mesa-compilers) for the
                                   GPU the profile names ("gpu": "Mali-G57") and show its
                                   cycles beside the model's; the verdicts stay the model's.
                                   The tool: PATH, else $JCF_MESA_DIR/bin, then jcf-mesa/bin
                                   in $XDG_CACHE_HOME and ~/.cache, then $PATH.
                                   A missing or failing tool is a warning: "model only"
            --backend-timeout S    give up on bifrost_compiler after S seconds per program
                                   (default 60)
  inspect   Print what a bundle holds: targets, passes, programs (like Filament's matinfo).
            --json                 the same as JSON (passes, programs with both stages'
                                   source, targets, camera, lights; see docs/bundle.md)
            --source PROGRAM       print one program's GLSL ES 3.00 vertex and fragment source

  serve     A live preview on http://127.0.0.1:P/ (127.0.0.1 only unless --lan): the page
            draws each CONFIG's bundle on the molecules (WebGL 2, the web build of the
            runtime), with the budget table and the device's frame time beside the budget's. Each save of a
            CONFIG recompiles it (only the programs it changed: the variant cache) and pushes
            the bundle, budget and diagnostics to the page; a CONFIG with errors shows them
            with their lines and the last good bundle keeps drawing. Over budget is previewed
            and marked OVER. Serves only the page, the bundles and the molecules named here
            (docs/compiler.md "Live preview: jcfc serve"). Runs until Ctrl-C.
            --molecule FILE        a molecule to draw (repeatable; .xyz .mol .sdf .pdb .cif ...)
            --port P               the port (default 8000; 0: any free one, printed)
            --lan                  for a phone on the same network: bind this machine's LAN
                                   address and admit only requests carrying the random token
                                   of the printed URL (403 otherwise); prints a QR code of the
                                   URL. No TLS: use it on a network you trust
            --bind ADDR            the IPv4 address to bind with --lan (implies --lan)
            --record FILE          append each frame time a page measures as a JSON line
            --web-root DIR         the web build's page (default build-web/web, from
                                   scripts/build-web, here or in jcfc's source tree)
            --profile, -j, --cache-dir, --no-cache, --cache-size   as for compile

Exit status:
  0  success: every file is valid (warnings allowed); compile: the bundle is written
  1  at least one file has errors; compile: invalid, over budget, or not written
  2  usage error (unknown command or option, no file given, a --report name that does not
     end in .json or .md, an unknown --profile); nothing is written

The JCF format is documented in docs/jcf.md.
)";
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

}  // namespace

ArgsResult parseArgs(const std::vector<std::string>& argv) {
  ArgsResult result;
  if (argv.empty()) {
    result.error = "no command given";
    return result;
  }
  const std::string& command = argv[0];
  Args args;
  if (command == "--help" || command == "-h" || command == "help") {
    args.command = Command::Help;
  } else if (command == "--version") {
    args.command = Command::Version;
  } else if (command == "check") {
    args.command = Command::Check;
    bool optionsEnded = false;
    for (std::size_t i = 1; i < argv.size(); ++i) {
      const std::string& a = argv[i];
      if (!optionsEnded && a == "--") {
        optionsEnded = true;
      } else if (!optionsEnded && a == "--json") {
        args.check.json = true;
      } else if (!optionsEnded && a == "--summary") {
        args.check.summary = true;
      } else if (!optionsEnded && a == "--warnings-as-errors") {
        args.check.warningsAsErrors = true;
      } else if (!optionsEnded && a.size() > 1 && a[0] == '-') {
        result.error = "unknown option '" + a + "' for check";
        return result;
      } else {
        args.check.files.push_back(a);
      }
    }
    if (args.check.files.empty()) {
      result.error = "check needs at least one FILE";
      return result;
    }
  } else if (command == "compile") {
    args.command = Command::Compile;
    for (std::size_t i = 1; i < argv.size(); ++i) {
      const std::string& a = argv[i];
      if (a == "-o" || a == "--output") {
        if (i + 1 == argv.size()) {
          result.error = a + " needs a file name";
          return result;
        }
        args.compile.output = argv[++i];
      } else if (a == "--profile" || a == "--report") {
        if (i + 1 == argv.size()) {
          result.error = a + " needs a value";
          return result;
        }
        if (a == "--profile")
          args.compile.profile = argv[++i];
        else
          args.compile.reports.push_back(argv[++i]);
      } else if (a == "--backend" || a.rfind("--backend=", 0) == 0) {
        std::string value = a.size() > 9 ? a.substr(10) : std::string();
        if (a == "--backend") {
          if (i + 1 == argv.size()) {
            result.error = "--backend needs a value (mesa-valhall or mesa-valhall=PATH)";
            return result;
          }
          value = argv[++i];
        }
        const std::string name = value.substr(0, value.find('='));
        if (name != "mesa-valhall") {
          result.error = "--backend takes mesa-valhall or mesa-valhall=PATH, got '" + value + "'";
          return result;
        }
        args.compile.backend = name;
        args.compile.backendTool = value.find('=') == std::string::npos
                                       ? std::string()
                                       : value.substr(value.find('=') + 1);
        if (value.find('=') != std::string::npos && args.compile.backendTool.empty()) {
          result.error = "--backend mesa-valhall=PATH needs a PATH after '='";
          return result;
        }
      } else if (a == "--backend-timeout") {
        const std::string value = i + 1 < argv.size() ? argv[++i] : std::string();
        if (value.empty() || value.size() > 4 ||
            value.find_first_not_of("0123456789") != std::string::npos || std::stoi(value) < 1 ||
            std::stoi(value) > 3600) {
          result.error = "--backend-timeout takes seconds from 1 to 3600, got '" + value + "'";
          return result;
        }
        args.compile.backendTimeoutSeconds = std::stoi(value);
      } else if (a == "--quiet") {
        args.compile.quiet = true;
      } else if (a == "--warnings-as-errors") {
        args.compile.warningsAsErrors = true;
      } else if (a == "--verbose") {
        args.compile.verbose = true;
      } else if (a == "--no-cache") {
        args.compile.noCache = true;
      } else if (a == "--cache-dir" || a == "--cache-size") {
        if (i + 1 == argv.size()) {
          result.error = a + " needs a value";
          return result;
        }
        const std::string& value = argv[++i];
        if (a == "--cache-dir" && value.empty()) {
          // "" is how the options say "the default": refused rather than silently meaning it.
          result.error =
              "--cache-dir needs a directory name, got ''; leave the option out for "
              "the default cache, or give --no-cache";
          return result;
        }
        if (a == "--cache-dir") {
          args.compile.cacheDir = value;
        } else if (!parseMegabytes(value, args.compile.cacheMaxMegabytes)) {
          result.error = "--cache-size takes megabytes from 1 to " +
                         std::to_string(kMaxCacheMegabytes) + ", got '" + value + "'";
          return result;
        }
      } else if (a == "-j" || a == "--jobs" || (a.rfind("-j", 0) == 0 && a.size() > 2)) {
        std::string value = a.size() > 2 && a[1] == 'j' ? a.substr(2) : std::string();
        if (value.empty()) {
          if (i + 1 == argv.size()) {
            result.error = a + " needs a number of threads";
            return result;
          }
          value = argv[++i];
        }
        if (!parseJobs(value, args.compile.jobs)) {
          result.error = "-j takes a number of threads from 1 to " + std::to_string(kMaxJobs) +
                         ", got '" + value + "'";
          return result;
        }
      } else if (a.size() > 1 && a[0] == '-') {
        result.error = "unknown option '" + a + "' for compile";
        return result;
      } else {
        args.compile.configs.push_back(a);
      }
    }
    if (args.compile.configs.empty() || args.compile.output.empty()) {
      result.error = "compile needs CONFIG and -o OUT.bundle (or CONFIG... and -o DIR)";
      return result;
    }
    if (args.compile.noCache && !args.compile.cacheDir.empty()) {
      result.error = "--no-cache and --cache-dir contradict each other: give one";
      return result;
    }
    for (const auto& report : args.compile.reports)
      if (!reportFormatOf(report)) {
        result.error = "--report " + report + ": the file name must end in .json or .md";
        return result;
      }
  } else if (command == "serve") {
    args.command = Command::Serve;
    serve::ServeOptions& serve = args.serve;
    for (std::size_t i = 1; i < argv.size(); ++i) {
      const std::string& a = argv[i];
      const bool takesValue = a == "--molecule" || a == "--port" || a == "--profile" ||
                              a == "--web-root" || a == "--host" || a == "--bind" ||
                              a == "--record" || a == "--cache-dir" || a == "--cache-size" ||
                              a == "-j" || a == "--jobs";
      if (takesValue && i + 1 == argv.size()) {
        result.error = a + " needs a value";
        return result;
      }
      if (a == "--molecule") {
        serve.molecules.push_back(argv[++i]);
      } else if (a == "--port") {
        const std::string& value = argv[++i];
        if (value.empty() || value.size() > 5 ||
            value.find_first_not_of("0123456789") != std::string::npos ||
            std::stoi(value) > 65535) {
          result.error = "--port takes 0 (any free port) to 65535, got '" + value + "'";
          return result;
        }
        serve.port = std::stoi(value);
      } else if (a == "--profile") {
        serve.profile = argv[++i];
      } else if (a == "--web-root") {
        serve.webRoot = argv[++i];
      } else if (a == "--lan") {
        serve.lan = true;
      } else if (a == "--bind" || a.rfind("--bind=", 0) == 0) {
        const std::string value = a == "--bind" ? argv[++i] : a.substr(7);
        if (!isIpv4Address(value) || value == "0.0.0.0") {
          result.error =
              "--bind takes one IPv4 address of this machine (for example "
              "192.168.1.20), got '" +
              value +
              "': jcfc serve binds 127.0.0.1 only, or with --lan one address and "
              "a token (every interface, 0.0.0.0, is refused)";
          return result;
        }
        serve.lan = true;
        serve.bindAddress = value;
      } else if (a == "--host" || a.rfind("--host=", 0) == 0) {
        const std::string value = a == "--host" ? argv[++i] : a.substr(7);
        result.error = "jcfc serve binds 127.0.0.1 only, refusing --host " + value +
                       ": the preview hands your files to whoever can connect. For a phone on "
                       "the same network use --lan (a token guards every request; --bind ADDR "
                       "picks the address); from another machine, forward the port "
                       "(ssh -L 8000:127.0.0.1:8000 HOST)";
        return result;
      } else if (a == "--record") {
        serve.recordFile = argv[++i];
      } else if (a == "--no-cache") {
        serve.cache.disabled = true;
      } else if (a == "--cache-dir") {
        serve.cache.directory = argv[++i];
      } else if (a == "--cache-size") {
        const std::string& value = argv[++i];
        if (!parseMegabytes(value, serve.cache.maxMegabytes)) {
          result.error = "--cache-size takes megabytes from 1 to " +
                         std::to_string(kMaxCacheMegabytes) + ", got '" + value + "'";
          return result;
        }
      } else if (a == "-j" || a == "--jobs") {
        const std::string& value = argv[++i];
        if (!parseJobs(value, serve.jobs)) {
          result.error = "-j takes a number of threads from 1 to " + std::to_string(kMaxJobs) +
                         ", got '" + value + "'";
          return result;
        }
      } else if (a.size() > 1 && a[0] == '-') {
        result.error = "unknown option '" + a + "' for serve";
        return result;
      } else {
        serve.configs.push_back(a);
      }
    }
    if (serve.configs.empty()) {
      result.error = "serve needs at least one CONFIG";
      return result;
    }
    if (serve.cache.disabled && !serve.cache.directory.empty()) {
      result.error = "--no-cache and --cache-dir contradict each other: give one";
      return result;
    }
  } else if (command == "inspect") {
    args.command = Command::Inspect;
    for (std::size_t i = 1; i < argv.size(); ++i) {
      const std::string& a = argv[i];
      if (a == "--json") {
        args.inspect.json = true;
      } else if (a == "--source") {
        if (i + 1 == argv.size()) {
          result.error = "--source needs a PROGRAM name";
          return result;
        }
        args.inspect.sourceOf = argv[++i];
      } else if (a.size() > 1 && a[0] == '-') {
        result.error = "unknown option '" + a + "' for inspect";
        return result;
      } else if (args.inspect.bundle.empty()) {
        args.inspect.bundle = a;
      } else {
        result.error = "inspect takes one BUNDLE";
        return result;
      }
    }
    if (args.inspect.bundle.empty()) {
      result.error = "inspect needs a BUNDLE";
      return result;
    }
  } else {
    result.error = "unknown command '" + command + "'";
    return result;
  }
  result.args = args;
  return result;
}

}  // namespace jcf::cli
