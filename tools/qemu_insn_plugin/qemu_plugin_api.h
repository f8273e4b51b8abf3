/* The part of QEMU's TCG plugin API (version 1, QEMU 7.x) that insn_window.c uses.
 *
 * Debian packages QEMU with plugin support (qemu-system-arm exports the qemu_plugin_*
 * functions) but installs no qemu-plugin.h: no Debian package ships it (checked for
 * bookworm: qemu-system-common, qemu-system-arm, qemu-system-data, qemu-user,
 * qemu-utils; there is no qemu -dev package). These declarations are written from the
 * API's documentation (QEMU docs/devel/tcg-plugins.rst, "API"); a plugin resolves them
 * against the running QEMU when it is loaded. */
#ifndef PARDYN_QEMU_PLUGIN_API_H
#define PARDYN_QEMU_PLUGIN_API_H

#include <stddef.h>
#include <stdint.h>

#define PARDYN_QEMU_PLUGIN_EXPORT __attribute__((visibility("default")))
/* QEMU 7.x accepts plugins built against API versions 0 and 1. */
#define PARDYN_QEMU_PLUGIN_API_VERSION 1

typedef uint64_t qemu_plugin_id_t;
typedef struct qemu_info_t qemu_info_t; /* read by no one here: kept opaque */
struct qemu_plugin_tb;
struct qemu_plugin_insn;

enum qemu_plugin_cb_flags { QEMU_PLUGIN_CB_NO_REGS, QEMU_PLUGIN_CB_R_REGS, QEMU_PLUGIN_CB_RW_REGS };

typedef void (*qemu_plugin_vcpu_udata_cb_t)(unsigned int vcpu_index, void* userdata);
typedef void (*qemu_plugin_vcpu_tb_trans_cb_t)(qemu_plugin_id_t id, struct qemu_plugin_tb* tb);
typedef void (*qemu_plugin_udata_cb_t)(qemu_plugin_id_t id, void* userdata);

void qemu_plugin_register_vcpu_tb_trans_cb(qemu_plugin_id_t id, qemu_plugin_vcpu_tb_trans_cb_t cb);
size_t qemu_plugin_tb_n_insns(const struct qemu_plugin_tb* tb);
struct qemu_plugin_insn* qemu_plugin_tb_get_insn(const struct qemu_plugin_tb* tb, size_t idx);
uint64_t qemu_plugin_insn_vaddr(const struct qemu_plugin_insn* insn);
void qemu_plugin_register_vcpu_insn_exec_cb(struct qemu_plugin_insn* insn, qemu_plugin_vcpu_udata_cb_t cb,
                                            enum qemu_plugin_cb_flags flags, void* userdata);
void qemu_plugin_register_atexit_cb(qemu_plugin_id_t id, qemu_plugin_udata_cb_t cb, void* userdata);
void qemu_plugin_outs(const char* string);

#endif
