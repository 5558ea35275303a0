#pragma once
// A second copy of the hottest per-loop functions (physics step, attitude, position and motor control), compiled for
// AVX and run on CPUs that have it (every Intel and AMD x86-64 CPU since 2011). Both copies come from the same
// source, so they do the same IEEE operations in the same order and give the same bits: target("avx") enables no
// FMA and the components build with -ffp-contract=off, so no multiply-add is ever contracted, and libm calls go to
// the same functions (glibc picks its variant by CPU, not by caller). What AVX buys is VEX's three-operand
// instructions: SSE2's two-operand ones overwrite an operand, so most operations need a register copy first (a fifth
// of the attitude controller's instructions, a quarter of the physics step's).
//
// Only GCC on x86-64 without -mavx has the two copies (SKYWEAVE_AVX_COPY); Clang (the fuzz build), other targets and
// -mavx builds have the one copy. A function f with a copy: its body inline in the .cpp, compiled into f_plain (out
// of line, the build's baseline instructions: what the tests compare the AVX copy with) and, under SKYWEAVE_AVX_COPY,
// into f_avx (declared with SKYWEAVE_AVX_COPY_ATTRIBUTES); f itself is inline in the header and only picks one,
// SKYWEAVE_CALL_CPU_COPY(f_avx, f_plain, args...), so that its caller calls the copy directly (an out-of-line picker
// cannot tail-call a function returning a struct: ~7 instructions a call).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__AVX__)
#define SKYWEAVE_AVX_COPY 1
#endif

#if defined(SKYWEAVE_AVX_COPY)
// The AVX copy out of line (the function that picks a copy is a flag test and a jump), with 128-bit vectors only:
// 256-bit ones made the physics copy realign its stack on every call and need a vzeroupper, for nothing at these
// sizes. The helpers it calls inline (always_inline or small) are compiled into each copy.
#define SKYWEAVE_AVX_COPY_ATTRIBUTES gnu::target("avx,prefer-vector-width=128"), gnu::noinline

namespace skyweave::autopilot {

inline bool cpu_has_avx() {
  __builtin_cpu_init();  // (before main() the CPU model is not necessarily set up yet)
  return __builtin_cpu_supports("avx") != 0;
}
/// This CPU runs the AVX copies. Known once, before main(), by static initialisation; a call before then takes the
/// baseline copy, with the same result.
inline const bool kCpuHasAvx = cpu_has_avx();

}  // namespace skyweave::autopilot

/// The body of a function with two copies: returns avx_copy(args...) on CPUs with AVX, baseline_copy(args...) on
/// the others (void functions too: a void expression may be returned).
#define SKYWEAVE_CALL_CPU_COPY(avx_copy, baseline_copy, ...) \
  return ::skyweave::autopilot::kCpuHasAvx ? avx_copy(__VA_ARGS__) : baseline_copy(__VA_ARGS__)
#else
#define SKYWEAVE_CALL_CPU_COPY(avx_copy, baseline_copy, ...) return baseline_copy(__VA_ARGS__)
#endif
