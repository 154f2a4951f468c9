#include "cli/usage_text.h"

#include <vector>

namespace jcf::cli {
namespace {

// The whole text, in three parts the per-command help is cut from: the usage lines, the
// commands (each block starts with "  NAME" at column 2) and the exit status.
constexpr std::string_view kText = R"(jcfc - the JCF shader-permutation compiler

Usage:
  jcfc check [--json] [--summary] [--warnings-as-errors] FILE...|-
  jcfc compile CONFIG -o OUT.bundle [--profile NAME|FILE] [--report FILE.json|FILE.md]... [-j N]
               [--cache-dir DIR | --no-cache] [--cache-size MB] [--quiet] [--verbose] [--json]
               [--warnings-as-errors] [--backend mesa-valhall[=PATH]] [--backend-timeout S]
               [--depfile FILE]
  jcfc compile CONFIG... -o DIR [options as above]
  jcfc inspect [--json] [--source PROGRAM] BUNDLE
  jcfc serve CONFIG... [--molecule FILE]... [--port P] [--lan [--bind ADDR]] [--record FILE]
             [--profile NAME|FILE] [--web-root DIR] [-j N] [--cache-dir DIR | --no-cache]
             [--cache-size MB]
  jcfc COMMAND --help | jcfc help [COMMAND] | jcfc --help
  jcfc --version

Options take their value as the next argument or after '=' (--output=OUT.bundle, -j4); after
'--' every argument is a file.

Commands:
  check     Parse and validate JSON config files (JCF); FILE - reads standard input. Prints
            every problem at once on standard error as
            FILE:LINE:COLUMN: error|warning: /json/pointer: what is wrong
            FILE:LINE:COLUMN: note: how to fix it
            and one verdict line per file on standard output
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
            --depfile FILE         with the bundle, a Make-style depfile of the files read (the
                                   JCF, the profile) for Ninja or CMake's DEPFILE; one CONFIG
            --quiet                print only the budget table
            --json                 print {"files": [{"file", "valid", "written",
                                   "diagnostics": [...]}]} on standard output (as check --json)
                                   instead of the pass list and the budget table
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

std::vector<std::string_view> linesOf(std::string_view text) {
  std::vector<std::string_view> lines;
  for (std::size_t start = 0; start < text.size();) {
    const std::size_t end = text.find('\n', start);
    const std::size_t stop = end == std::string_view::npos ? text.size() : end + 1;
    lines.push_back(text.substr(start, stop - start));
    start = stop;
  }
  return lines;
}

// A line that starts a block of its own: two spaces, then a lowercase word.
bool startsBlock(std::string_view line) {
  return line.size() > 2 && line[0] == ' ' && line[1] == ' ' && line[2] >= 'a' && line[2] <= 'z';
}

bool startsWithWord(std::string_view line, std::string_view word) {
  return line.substr(0, word.size()) == word &&
         (line.size() == word.size() || line[word.size()] == ' ' || line[word.size()] == '\n');
}

// The blocks of `section` whose first line starts with `prefix` (continuation lines included).
std::string blocksOf(std::string_view section, std::string_view prefix) {
  std::string out;
  bool in = false;
  for (std::string_view line : linesOf(section)) {
    if (startsBlock(line)) in = startsWithWord(line, prefix);
    if (in) out += line;
  }
  return out;
}

}  // namespace

std::string usageText(std::string_view command) {
  if (command.empty()) return std::string(kText);
  const std::size_t usage = kText.find("Usage:\n"), commands = kText.find("Commands:\n"),
                    exit = kText.find("Exit status:\n");
  const std::string_view title = kText.substr(0, usage);
  const std::string_view usageLines = kText.substr(usage + 7, commands - usage - 7);
  const std::string_view commandBlocks = kText.substr(commands + 10, exit - commands - 10);
  const std::string name(command);
  return std::string(title) + "Usage:\n" + blocksOf(usageLines, "  jcfc " + name) + "\n" +
         blocksOf(commandBlocks, "  " + name) + "\n" + std::string(kText.substr(exit));
}

bool isCommand(std::string_view word) {
  return word == "check" || word == "compile" || word == "inspect" || word == "serve";
}

}  // namespace jcf::cli
