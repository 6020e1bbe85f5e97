#pragma once
// FRACTURE_WIDE_CLONES on a function compiles it twice, for the build's baseline
// (FRACTURE_ARCH, x86-64-v3 by default) and for x86-64-v4 (AVX-512), and picks one at
// load time from the processor (a GNU ifunc), so the binary stays portable. Both clones
// give the same bits: each lane's operations are IEEE-rounded alike at any vector width,
// and -ffp-contract=off keeps a*b+c unfused in both. Used on the blocked element
// passes, whose 8-lane loops fill one AVX-512 register (bench/bench_forces: see the
// README's Performance section). GCC only; other compilers get the baseline alone.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(FRACTURE_NO_WIDE_CLONES)
#define FRACTURE_WIDE_CLONES __attribute__((target_clones("arch=x86-64-v4", "default")))
#else
#define FRACTURE_WIDE_CLONES
#endif
