#!/usr/bin/env bash
# Checks, in the disassembly of a binary, what lets one portable binary carry
# AVX2 and AVX-512 rollout kernels (core/kernel.h, domains/domain_impl.h):
#   1. AVX instructions (VEX or EVEX encoded: mnemonics v..., and the AVX-512
#      mask instructions k...) appear only in the kernel functions
#      DomainImpl<D>::LockStepAvx2 and ::LockStepAvx512 (and their clones):
#      no other function, and in particular no shared inline function the
#      linker could have picked from AVX-compiled code, executes them, so a
#      CPU with SSE2 only runs the binary with the sse2 kernel;
#   2. each domain has both kernels, the avx2 one using YMM registers and the
#      avx512 one ZMM registers (they are compiled for their targets);
#   3. no fused multiply-add anywhere (-ffp-contract=off: the kernels give
#      the sse2 kernel's bits) and no call into glibc's vector math (libmvec,
#      _ZGV...), whose results differ from the scalar functions'.
#
#   tests/domains/kernel_isa_check.sh BINARY
#
# Exit 0 when all hold, 1 with the offending functions otherwise, 77 (CTest's
# skip) without objdump.
set -euo pipefail
[ $# -eq 1 ] || { echo "usage: $0 BINARY" >&2; exit 2; }
command -v objdump >/dev/null || { echo "kernel_isa_check: objdump not found, skipped"; exit 77; }
objdump -d --no-show-raw-insn -C "$1" | awk '
  /^[0-9a-f]+ <.*>:$/ {
    fn = $0; sub(/^[0-9a-f]+ </, "", fn); sub(/>:$/, "", fn)
    kernel = ""
    if (fn ~ /::LockStepAvx2(<[^>]*>)?\(/) kernel = "avx2"
    if (fn ~ /::LockStepAvx512(<[^>]*>)?\(/) kernel = "avx512"
    if (kernel != "") {
      domain = fn; sub(/::LockStepAvx.*/, "", domain); sub(/^void /, "", domain)
      kernels[kernel SUBSEP domain] = 1
    }
    next
  }
  /^ *[0-9a-f]+:\t/ {
    n = split($0, part, "\t"); insn = part[n]; mnemonic = insn; sub(/[ \t].*/, "", mnemonic)
    if (mnemonic ~ /^vf(n)?m(add|sub)/) fma[fn] = 1
    if (insn ~ /<_ZGV/) libmvec[fn] = 1
    if (mnemonic ~ /^(v|k(mov|and|or|xor|not|test|shift|unpck|add))/ && kernel == "") wide[fn] = 1
    if (kernel == "avx2" && insn ~ /%ymm/) ymm[domain] = 1
    if (kernel == "avx512" && insn ~ /%zmm/) zmm[domain] = 1
  }
  END {
    bad = 0
    for (f in wide) { print "AVX instructions outside the kernels: " f; bad = 1 }
    for (f in fma) { print "fused multiply-add in: " f; bad = 1 }
    for (f in libmvec) { print "vector math (libmvec) called in: " f; bad = 1 }
    count = 0
    for (k in kernels) {
      count++
      split(k, kd, SUBSEP)
      if (kd[1] == "avx2" && !(kd[2] in ymm)) { print "no YMM register in the avx2 kernel of " kd[2]; bad = 1 }
      if (kd[1] == "avx512" && !(kd[2] in zmm)) { print "no ZMM register in the avx512 kernel of " kd[2]; bad = 1 }
    }
    for (k in kernels) {
      split(k, kd, SUBSEP)
      other = (kd[1] == "avx2" ? "avx512" : "avx2") SUBSEP kd[2]
      if (!(other in kernels)) { print "only one kernel for " kd[2]; bad = 1 }
    }
    if (count == 0) { print "no kernel function found"; bad = 1 }
    printf "kernel_isa_check: %d kernel functions; AVX instructions only there: %s\n", count, bad ? "NO" : "yes"
    exit bad
  }'
