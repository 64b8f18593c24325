"""The chromosome: a genome's evolved genes as bits, for the genetic algorithm.

Each evolved gene is ``BITS_PER_GENE`` bits, Gray-coded, mapped linearly onto its range's
``2**bits`` levels; an integer gene (``INTEGER_GENES``) codes each value as one, and a
centred gene (``CENTRED_GENES``) ``2**bits - 1`` levels, so that its 0 is one.
"""

from __future__ import annotations

import numpy as np

from .genome import (BITS_PER_GENE, CENTRED_GENES, INTEGER_GENES, Genome, GenomeError,
                     gene_range)


def _levels(name: str, bits: int) -> int:
    if name in INTEGER_GENES:
        lo, hi = gene_range(name)
        return hi - lo + 1
    if name in CENTRED_GENES:
        return 2 ** bits - 1
    return 2 ** bits


def _to_gray(n: np.ndarray) -> np.ndarray:
    return n ^ (n >> 1)


def _from_gray(g: np.ndarray) -> np.ndarray:
    n = g.copy()
    shift = g >> 1
    while np.any(shift):
        n ^= shift
        shift >>= 1
    return n


def gene_bits(name: str, bits: int = BITS_PER_GENE) -> int:
    if name in INTEGER_GENES:
        return max(1, (_levels(name, bits) - 1).bit_length())
    return bits


def chromosome_length(names, bits: int = BITS_PER_GENE) -> int:
    return sum(gene_bits(name, bits) for name in names)


def quantize(genome: Genome, names, bits: int = BITS_PER_GENE) -> Genome:
    """The genome with the named genes rounded to the nearest chromosome level."""
    return decode(encode(genome, names, bits), names, base=genome, bits=bits)


def encode(genome: Genome, names, bits: int = BITS_PER_GENE) -> np.ndarray:
    """Bit array (uint8) of the named genes, each Gray-coded on its range's levels."""
    chunks = []
    for name in names:
        nbits = gene_bits(name, bits)
        lo, hi = gene_range(name)
        top = _levels(name, bits) - 1
        level = int(round((getattr(genome, name) - lo) / (hi - lo) * top))
        gray = int(_to_gray(np.array(level)))
        chunks.append([(gray >> (nbits - 1 - i)) & 1 for i in range(nbits)])
    return np.array([bit for chunk in chunks for bit in chunk], dtype=np.uint8)


def decode(chromosome, names, *, base: Genome, bits: int = BITS_PER_GENE) -> Genome:
    """The genome ``base`` with the named genes read from ``chromosome``."""
    chromosome = np.asarray(chromosome, dtype=np.int64)
    if chromosome.shape != (chromosome_length(names, bits),):
        raise GenomeError(f"chromosome must have {chromosome_length(names, bits)} bits, "
                          f"got {chromosome.shape}")
    values, position = {}, 0
    for name in names:
        nbits = gene_bits(name, bits)
        gray = 0
        for bit in chromosome[position:position + nbits]:
            gray = (gray << 1) | int(bit)
        position += nbits
        level = int(_from_gray(np.array(gray)))
        lo, hi = gene_range(name)
        top = _levels(name, bits) - 1
        if name in INTEGER_GENES:
            values[name] = int(lo + min(level, top))
        else:
            values[name] = float(lo + (hi - lo) * min(level, top) / top)
    return base.replace(**values)
