// Keeps one EGL display initialized for the whole test process, as an application does.
//
// Why: each HeadlessContext that drops the display's last reference calls eglTerminate, and
// Mesa then dlcloses its driver (swrast_dri.so); the next test loads it again. Under
// LeakSanitizer every reload showed "Indirect leak of 56 byte(s) ... calloc ... <unknown
// module>": allocations made by the unloaded swrast_dri.so (offsets 0xb8edaf/0xb8edd3 in its
// mapping, checked with LD_DEBUG=files) that only its static data pointed to. With the driver
// kept mapped (LD_PRELOAD=.../swrast_dri.so) there is no leak at all, and since the frames
// belong to no module by report time, no LSan suppression (leak:swrast_dri.so, leak:libgallium)
// can match them. The same two calloc blocks are reported when the driver is unloaded once,
// after all tests, before LeakSanitizer's exit check. So this environment creates one context
// before the tests and never destroys it: the driver is loaded once and stays mapped until
// exit (the context stays reachable through a global pointer, so it is not itself a leak).
// The tests still create and destroy their own contexts on the shared display.
//
// A second block shows the same mechanism on AMD Zen CPUs only (so it depends on the machine,
// not on the Debian revision): "Direct leak of 128 byte(s) ... __interceptor_realloc ...
// <unknown module>", from eglInitialize. In swrast_dri.so's mapping (base from LD_DEBUG=files)
// the caller is at 0xbfed5: realloc(masks, (n + 1) << 7) in cpuid code under pthread_once. That
// is Mesa 22.3.6's src/util/u_cpu_detect.c (apt-get source mesa; Debian's patches leave it
// alone): _util_cpu_detect_once -> get_cpu_topology, which on AMD Zen grows
// util_cpu_caps.L3_affinity_mask by one 128-byte util_affinity_mask (UTIL_MAX_CPUS = 1024 bits)
// per L3 cache.
// util_cpu_caps is static data of the driver, kept for the process and never freed by design;
// only an unload makes it unreachable. budget_tests' Mesa cross-check called eglTerminate
// itself and so failed on every AMD machine; it now uses this environment too, and with the
// driver kept there is nothing to suppress.
//
// Under AddressSanitizer the process also stays single-threaded: LeakSanitizer's exit check
// stops every thread with ptrace from a tracer task, and once in 313 tests under load that
// tracer crashed ("Tracer caught signal 11") after a test had passed. At that moment Mesa's
// atexit handler has just joined its disk-cache queue thread ("disk$0": it is alive during the
// test and gone by the leak check, per LSAN_OPTIONS=log_threads=1), and a joined thread's
// kernel task outlives pthread_join briefly (the join wakes on CLONE_CHILD_CLEARTID, before the
// task is reaped), a window that widens when the machine is loaded; the driver's four other
// threads are stopped and scanned on every exit too. With LP_NUM_THREADS=0 (llvmpipe draws on
// the calling thread: the same pixels) and MESA_SHADER_CACHE_DISABLE=true there is no other
// thread to race with. The program-cache tests need Mesa's shader cache (without it llvmpipe
// offers no program binary format), so their ctest entries set MESA_SHADER_CACHE_DISABLE=false,
// which is kept here; scripts/test sets LP_NUM_THREADS=0 for the sanitizer run's CLI tests, and
// Gles.SanitizerRunsAreSingleThreaded checks what remains. The same tracer crash also comes,
// deterministically for a given heap layout, from clang 14's dynamic-TLS interceptor misreading
// swrast_dri.so's TLS block: scripts/test runs with intercept_tls_get_addr=0 for that.
#include <gtest/gtest.h>

#include <cstdlib>
#include <optional>
#include <string>

#include "jcf/gles/headless_context.h"
#include "under_asan.h"

namespace {

class KeepDisplayInitialized : public ::testing::Environment {
 public:
  void SetUp() override {
#ifdef JCF_UNDER_ASAN
    setenv("LP_NUM_THREADS", "0", 1);
    setenv("MESA_SHADER_CACHE_DISABLE", "true", 0);
#endif
#ifdef JCF_GLES_ENVIRONMENT_NO_SHADER_CACHE
    // budget_tests reads Mesa's NIR dump of each compile, which a shader-cache hit skips. The
    // cache is opened with the display, here, so a later setenv would come too late.
    setenv("MESA_SHADER_CACHE_DISABLE", "true", 1);
#endif
    std::string error;
    if (keeper == nullptr) {
      // No context is not fatal here: every test then fails with its own error message.
      keeper =
          new std::optional<jcf::gles::HeadlessContext>(jcf::gles::HeadlessContext::create(error));
    }
  }

 private:
  // Deliberately never deleted (see above).
  static inline std::optional<jcf::gles::HeadlessContext>* keeper = nullptr;
};

[[maybe_unused]] ::testing::Environment* const kEnvironment =
    ::testing::AddGlobalTestEnvironment(new KeepDisplayInitialized);

}  // namespace
