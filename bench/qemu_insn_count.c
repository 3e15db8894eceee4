/* A QEMU TCG plugin that counts the guest's executed instructions and, each time the guest
   executes the instruction at address `mark`, writes the count so far as one line to `out`:

     qemu-system-arm ... -plugin ./libqemu_insn_count.so,mark=0x1234,out=counts.txt[,profile=pcs.txt]

   With profile=FILE it also writes, at exit, one line "ADDRESS COUNT" per guest instruction
   executed (hexadecimal address, times executed over the whole run): bench/target_profile.py
   folds them into instructions per function with the ELF's symbol table, which says where
   an update()'s instructions go.

   The target test brackets every update() with calls of rf_mark() (tests/target/firmware/
   replay_main.cpp); the difference of two lines is the instructions in between, counted
   exactly (one inline add per executed guest instruction, no sampling).

   Debian's QEMU is built with plugin support but ships neither the example plugins nor
   qemu-plugin.h, so the few entry points used are declared here as the QEMU plugin API
   documents them (docs/devel/tcg-plugins.rst, plugin API version 1 as in QEMU 7.2). */
#include <inttypes.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef uint64_t qemu_plugin_id_t;
typedef struct qemu_info_t qemu_info_t; /* not read */
struct qemu_plugin_tb;
struct qemu_plugin_insn;
enum qemu_plugin_cb_flags { QEMU_PLUGIN_CB_NO_REGS = 0 };
enum qemu_plugin_op { QEMU_PLUGIN_INLINE_ADD_U64 = 0 };

typedef void (*qemu_plugin_vcpu_tb_trans_cb_t)(qemu_plugin_id_t id, struct qemu_plugin_tb* tb);
typedef void (*qemu_plugin_vcpu_udata_cb_t)(unsigned int vcpu_index, void* userdata);
typedef void (*qemu_plugin_udata_cb_t)(qemu_plugin_id_t id, void* userdata);

void qemu_plugin_register_vcpu_tb_trans_cb(qemu_plugin_id_t id, qemu_plugin_vcpu_tb_trans_cb_t cb);
size_t qemu_plugin_tb_n_insns(const struct qemu_plugin_tb* tb);
struct qemu_plugin_insn* qemu_plugin_tb_get_insn(const struct qemu_plugin_tb* tb, size_t idx);
uint64_t qemu_plugin_insn_vaddr(const struct qemu_plugin_insn* insn);
void qemu_plugin_register_vcpu_insn_exec_inline(struct qemu_plugin_insn* insn, enum qemu_plugin_op op,
                                                void* ptr, uint64_t imm);
void qemu_plugin_register_vcpu_insn_exec_cb(struct qemu_plugin_insn* insn, qemu_plugin_vcpu_udata_cb_t cb,
                                            enum qemu_plugin_cb_flags flags, void* userdata);
void qemu_plugin_register_atexit_cb(qemu_plugin_id_t id, qemu_plugin_udata_cb_t cb, void* userdata);

__attribute__((visibility("default"))) int qemu_plugin_version = 1;

static uint64_t executed; /* one vCPU: the mps2 boards have a single core */
static uint64_t mark_address = UINT64_MAX;
static FILE* out;
static FILE* profile;

/* One counter per translated instruction (profile=): a translation block may be
   translated again, so counters of one address are summed when written. */
struct pc_count {
  uint64_t vaddr, count;
  struct pc_count* next;
};
static struct pc_count* pcs;

static void on_mark(unsigned int vcpu_index, void* userdata) {
  (void)vcpu_index;
  (void)userdata;
  fprintf(out, "%" PRIu64 "\n", executed);
}

static void on_translate(qemu_plugin_id_t id, struct qemu_plugin_tb* tb) {
  (void)id;
  const size_t n = qemu_plugin_tb_n_insns(tb);
  for (size_t i = 0; i < n; ++i) {
    struct qemu_plugin_insn* insn = qemu_plugin_tb_get_insn(tb, i);
    qemu_plugin_register_vcpu_insn_exec_inline(insn, QEMU_PLUGIN_INLINE_ADD_U64, &executed, 1);
    if (profile) {
      struct pc_count* c = calloc(1, sizeof *c);
      if (c) {
        c->vaddr = qemu_plugin_insn_vaddr(insn);
        c->next = pcs;
        pcs = c;
        qemu_plugin_register_vcpu_insn_exec_inline(insn, QEMU_PLUGIN_INLINE_ADD_U64, &c->count, 1);
      }
    }
    if (qemu_plugin_insn_vaddr(insn) == mark_address) {
      qemu_plugin_register_vcpu_insn_exec_cb(insn, on_mark, QEMU_PLUGIN_CB_NO_REGS, NULL);
    }
  }
}

static void on_exit_(qemu_plugin_id_t id, void* userdata) {
  (void)id;
  (void)userdata;
  if (out) fflush(out);
  if (profile) {
    for (const struct pc_count* c = pcs; c; c = c->next)
      if (c->count) fprintf(profile, "%" PRIx64 " %" PRIu64 "\n", c->vaddr, c->count);
    fclose(profile);
  }
}

__attribute__((visibility("default"))) int qemu_plugin_install(qemu_plugin_id_t id, const qemu_info_t* info,
                                                               int argc, char** argv) {
  (void)info;
  const char* path = NULL;
  for (int i = 0; i < argc; ++i) {
    if (strncmp(argv[i], "mark=", 5) == 0) mark_address = strtoull(argv[i] + 5, NULL, 0) & ~(uint64_t)1;
    else if (strncmp(argv[i], "out=", 4) == 0) path = argv[i] + 4;
    else if (strncmp(argv[i], "profile=", 8) == 0) {
      profile = fopen(argv[i] + 8, "w");
      if (!profile) {
        fprintf(stderr, "qemu_insn_count: cannot write %s\n", argv[i] + 8);
        return -1;
      }
    }
    else {
      fprintf(stderr, "qemu_insn_count: unknown argument %s (expected mark=ADDRESS, out=FILE, profile=FILE)\n", argv[i]);
      return -1;
    }
  }
  if (!path || mark_address == UINT64_MAX) {
    fprintf(stderr, "qemu_insn_count: needs mark=ADDRESS and out=FILE\n");
    return -1;
  }
  out = fopen(path, "w");
  if (!out) {
    fprintf(stderr, "qemu_insn_count: cannot write %s\n", path);
    return -1;
  }
  qemu_plugin_register_vcpu_tb_trans_cb(id, on_translate);
  qemu_plugin_register_atexit_cb(id, on_exit_, NULL);
  return 0;
}
