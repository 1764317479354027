#pragma once
// Barrier for the threads of one time step. It spins briefly (a step's
// phases take tens of microseconds, so on an idle machine the partner arrives
// within the spin) and then sleeps in the kernel (futex on Linux, yield
// elsewhere) until woken: on a shared, oversubscribed machine a preempted
// partner then gets the core instead of a spinning waiter (OpenMP's default
// barrier spins for milliseconds, which made two threads 5x slower than one
// under load).
#include <atomic>
#include <climits>
#include <thread>

#if defined(__linux__)
#include <linux/futex.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

namespace dem {

class SpinBarrier {
public:
    explicit SpinBarrier(int parties) : parties_(parties) {}

    void wait()
    {
        const int gen = generation_.load(std::memory_order_acquire);
        if (arrived_.fetch_add(1, std::memory_order_acq_rel) == parties_ - 1) {
            arrived_.store(0, std::memory_order_relaxed);
            generation_.fetch_add(1, std::memory_order_release);
            if (sleepers_.load(std::memory_order_acquire) > 0) wake();
            return;
        }
        for (int spin = 0; spin < spinLimit; ++spin) {
            if (generation_.load(std::memory_order_acquire) != gen) return;
            pause();
        }
        sleepers_.fetch_add(1, std::memory_order_acq_rel);
        while (generation_.load(std::memory_order_acquire) == gen) sleep(gen);
        sleepers_.fetch_sub(1, std::memory_order_acq_rel);
    }

private:
    static constexpr int spinLimit = 2000; // ~40 us of pause instructions

    static void pause()
    {
#if defined(__x86_64__) || defined(__i386__)
        __builtin_ia32_pause();
#endif
    }

    // Blocks while generation_ == gen (returns at once if it has moved on).
    void sleep(int gen)
    {
#if defined(__linux__)
        syscall(SYS_futex, reinterpret_cast<int*>(&generation_), FUTEX_WAIT_PRIVATE, gen, nullptr, nullptr, 0);
#else
        (void)gen;
        std::this_thread::yield();
#endif
    }

    void wake()
    {
#if defined(__linux__)
        syscall(SYS_futex, reinterpret_cast<int*>(&generation_), FUTEX_WAKE_PRIVATE, INT_MAX, nullptr, nullptr, 0);
#endif
    }

    static_assert(sizeof(std::atomic<int>) == sizeof(int), "futex needs a plain int");
    const int parties_;
    std::atomic<int> arrived_{0};
    std::atomic<int> generation_{0};
    std::atomic<int> sleepers_{0};
};

} // namespace dem
