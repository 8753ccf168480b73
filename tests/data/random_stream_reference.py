#!/usr/bin/env python3
"""Reference values for physics::RandomStream.

A plain implementation of the 64-bit Mersenne Twister (Matsumoto &
Nishimura 1998; Nishimura 2000), with the parameters and seeding that the
C++ standard fixes for std::mt19937_64, and of the two transforms written in
stages/physics/random_stream.cpp (53-bit uniform on [0, 1), Marsaglia's
polar method). The standard's own check (the 10000th output of a
default-seeded engine is 9981545732273789042) is asserted first.

Run `python3 tests/data/random_stream_reference.py`; the numbers it prints
are hard-coded in tests/physics/lognormal_test.cpp.
"""
import math

MASK = (1 << 64) - 1


class MT64:
    N, M = 312, 156

    def __init__(self, seed):
        self.state = [seed & MASK]
        for i in range(1, self.N):
            prev = self.state[-1]
            self.state.append((6364136223846793005 * (prev ^ (prev >> 62)) + i) & MASK)
        self.index = self.N

    def twist(self):
        upper, lower = 0xFFFFFFFF80000000, 0x7FFFFFFF
        for i in range(self.N):
            x = (self.state[i] & upper) | (self.state[(i + 1) % self.N] & lower)
            xa = x >> 1
            if x & 1:
                xa ^= 0xB5026F5AA96619E9
            self.state[i] = self.state[(i + self.M) % self.N] ^ xa
        self.index = 0

    def next(self):
        if self.index >= self.N:
            self.twist()
        y = self.state[self.index]
        self.index += 1
        y ^= (y >> 29) & 0x5555555555555555
        y ^= (y << 17) & 0x71D67FFFEDA60000
        y ^= (y << 37) & 0xFFF7EEE000000000
        y ^= y >> 43
        return y & MASK


class Stream:
    def __init__(self, seed):
        self.engine = MT64(seed)
        self.spare = None

    def uniform01(self):
        return (self.engine.next() >> 11) * 2.0 ** -53

    def standard_normal(self):
        if self.spare is not None:
            value, self.spare = self.spare, None
            return value
        while True:
            u = 2.0 * self.uniform01() - 1.0
            v = 2.0 * self.uniform01() - 1.0
            s = u * u + v * v
            if 0.0 < s < 1.0:
                break
        factor = math.sqrt(-2.0 * math.log(s) / s)
        self.spare = v * factor
        return u * factor


def main():
    check = MT64(5489)
    for _ in range(9999):
        check.next()
    assert check.next() == 9981545732273789042
    for seed in (12345, 12346):
        s = Stream(seed)
        print("seed %d normals:" % seed, ", ".join(repr(s.standard_normal()) for _ in range(4)))
    for seed in (1, 2):
        print("seed %d first uniform01: %r" % (seed, Stream(seed).uniform01()))


if __name__ == "__main__":
    main()
