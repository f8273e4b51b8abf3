/* pardyn's QEMU TCG plugin: counts the guest instructions executed inside measurement
 * windows. A window opens when the guest executes the first instruction at address
 * `begin` and closes at the first instruction at address `end` (the entries of the
 * firmware's pardyn_fw_window_begin / _end markers, examples/firmware/measure.hpp):
 * the count covers every instruction from the first to the second, the begin marker's own
 * ones and the call of the end marker included (an empty window measures that overhead).
 *
 *   qemu-system-arm ... -plugin libpardyn_insn_window.so,begin=0x1f1,end=0x1f5 -d plugin
 *
 * Output, one line per closed window, through QEMU's log (-d plugin [-D file]):
 *   pardyn-insn window <n> insns <count>
 * With profile=<n>, the instructions of window n are also counted per address and
 * reported at exit, one line per executed address, for attributing them to functions:
 *   pardyn-insn pc <hex address> <count>
 * Every executed instruction is counted once, a conditional instruction whose condition
 * fails included (it is issued); an instruction interrupted by an exception before it
 * completes is counted when it is executed again. Addresses are Thumb-bit-free. */
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "qemu_plugin_api.h"

PARDYN_QEMU_PLUGIN_EXPORT int qemu_plugin_version = PARDYN_QEMU_PLUGIN_API_VERSION;

static uint64_t g_begin = UINT64_MAX, g_end = UINT64_MAX;
static uint64_t g_count;  /* instructions of the open window */
static int g_open;        /* a window is open */
static unsigned g_window; /* index of the next window */
static uint64_t g_total;  /* all instructions executed (reported at exit) */

/* Per-address counts of one window (profile=<n>), indexed by address / 2. */
#define PROFILE_SPAN (1u << 22) /* the first 4 MiB of the address space: the MPS2 code RAM */
static unsigned g_profile_window = UINT32_MAX;
static uint64_t* g_profile;

static void profile(const void* userdata) {
  if (g_profile && g_window == g_profile_window) {
    const uintptr_t pc = (uintptr_t)userdata;
    if (pc < PROFILE_SPAN) ++g_profile[pc >> 1];
  }
}

static void on_insn(unsigned int vcpu, void* userdata) {
  (void)vcpu;
  (void)userdata;
  ++g_total;
  if (g_open) {
    ++g_count;
    profile(userdata);
  }
}

static void on_begin(unsigned int vcpu, void* userdata) {
  (void)vcpu;
  (void)userdata;
  ++g_total;
  g_open = 1;
  g_count = 1;
  profile(userdata);
}

static void on_end(unsigned int vcpu, void* userdata) {
  (void)vcpu;
  (void)userdata;
  ++g_total;
  if (!g_open) return;
  char line[96];
  snprintf(line, sizeof line, "pardyn-insn window %u insns %" PRIu64 "\n", g_window, g_count);
  qemu_plugin_outs(line);
  ++g_window;
  g_open = 0;
}

static void on_translate(qemu_plugin_id_t id, struct qemu_plugin_tb* tb) {
  (void)id;
  const size_t n = qemu_plugin_tb_n_insns(tb);
  for (size_t i = 0; i < n; ++i) {
    struct qemu_plugin_insn* insn = qemu_plugin_tb_get_insn(tb, i);
    const uint64_t pc = qemu_plugin_insn_vaddr(insn);
    qemu_plugin_vcpu_udata_cb_t cb = pc == g_begin ? on_begin : pc == g_end ? on_end : on_insn;
    qemu_plugin_register_vcpu_insn_exec_cb(insn, cb, QEMU_PLUGIN_CB_NO_REGS, (void*)(uintptr_t)pc);
  }
}

static void on_qemu_exit(qemu_plugin_id_t id, void* userdata) {
  (void)id;
  (void)userdata;
  char line[96];
  if (g_profile) {
    for (uint64_t a = 0; a < PROFILE_SPAN / 2; ++a) {
      if (!g_profile[a]) continue;
      snprintf(line, sizeof line, "pardyn-insn pc %" PRIx64 " %" PRIu64 "\n", 2 * a, g_profile[a]);
      qemu_plugin_outs(line);
    }
    free(g_profile);
    g_profile = NULL;
  }
  snprintf(line, sizeof line, "pardyn-insn total %" PRIu64 " windows %u\n", g_total, g_window);
  qemu_plugin_outs(line);
}

static int parse_address(const char* arg, const char* key, uint64_t* out) {
  const size_t k = strlen(key);
  if (strncmp(arg, key, k) != 0 || arg[k] != '=') return 0;
  char* rest = NULL;
  *out = strtoull(arg + k + 1, &rest, 0) & ~(uint64_t)1; /* drop the Thumb bit */
  return rest != arg + k + 1 && *rest == '\0';
}

PARDYN_QEMU_PLUGIN_EXPORT int qemu_plugin_install(qemu_plugin_id_t id, const qemu_info_t* info, int argc,
                                                  char** argv) {
  (void)info;
  for (int i = 0; i < argc; ++i) {
    uint64_t window = 0;
    if (parse_address(argv[i], "begin", &g_begin) || parse_address(argv[i], "end", &g_end)) continue;
    if (strncmp(argv[i], "profile=", 8) == 0) {
      char* rest = NULL;
      window = strtoull(argv[i] + 8, &rest, 10);
      if (rest != argv[i] + 8 && *rest == '\0' && window < UINT32_MAX) {
        g_profile_window = (unsigned)window;
        g_profile = calloc(PROFILE_SPAN / 2, sizeof *g_profile);
        if (g_profile) continue;
      }
    }
    fprintf(stderr, "pardyn-insn: bad argument '%s' (expected begin=ADDR,end=ADDR[,profile=N])\n", argv[i]);
    return -1;
  }
  if (g_begin == UINT64_MAX || g_end == UINT64_MAX || g_begin == g_end) {
    fprintf(stderr, "pardyn-insn: need distinct begin=ADDR and end=ADDR\n");
    return -1;
  }
  qemu_plugin_register_vcpu_tb_trans_cb(id, on_translate);
  qemu_plugin_register_atexit_cb(id, on_qemu_exit, NULL);
  return 0;
}
