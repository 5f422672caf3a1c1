"""And/or graphs of two-handed assembly sequences (Mason 2001, section 7.5, figure 7.26).

Each node is a subassembly (a set of parts); each and-arc splits a node into
two smaller subassemblies that can be separated (equivalently, brought
together: assembly is disassembly reversed). A feasible assembly sequence is
a tree that picks one and-arc at every node down to single parts (Homem de
Mello and Sanderson 1990). The separability of two subassemblies is a
predicate supplied by the caller (from a local constraint analysis, a path
planner, or a table).

Examples
--------
The egg of figure 7.26 (our reading of the figure: the yolk can leave the
shell together with the white, or be tipped out of the shell halves with the
white staying behind; the white cannot be taken away from a yolk left in the
shell):

>>> from mechmanip.planning.assembly import and_or_graph, egg_separable
>>> g = and_or_graph(["shell", "white", "yolk"], egg_separable)
>>> g.count_sequences()
2
"""

from __future__ import annotations

import itertools
from collections.abc import Callable, Hashable, Iterable, Iterator
from dataclasses import dataclass
from functools import cache
from typing import Any

from mechmanip.errors import ValidationError

__all__ = [
    "AndOrGraph",
    "and_or_graph",
    "dressing_separable",
    "egg_separable",
]

Subassembly = frozenset[Hashable]
Separable = Callable[[Subassembly, Subassembly], bool]


@dataclass(frozen=True, slots=True)
class AndOrGraph:
    """An and/or graph of two-handed assembly sequences.

    Attributes
    ----------
    parts : tuple
        The parts, in the order given.
    arcs : dict
        ``arcs[node]`` is the tuple of and-arcs ``(A, B)`` of a subassembly
        ``node`` (frozensets, ``A | B == node``); single parts have none.

    Examples
    --------
    >>> g = and_or_graph("abc", lambda a, b: True)
    >>> len(g.nodes), g.count_sequences()
    (7, 3)
    """

    parts: tuple[Hashable, ...]
    arcs: dict[Subassembly, tuple[tuple[Subassembly, Subassembly], ...]]

    @property
    def root(self) -> Subassembly:
        """The complete assembly."""
        return frozenset(self.parts)

    @property
    def nodes(self) -> tuple[Subassembly, ...]:
        """All subassemblies reachable from the root, largest first."""
        return tuple(sorted(self.arcs, key=lambda s: (-len(s), sorted(map(repr, s)))))

    def count_sequences(self) -> int:
        """Number of feasible assembly trees (one and-arc per node).

        Examples
        --------
        >>> and_or_graph("abcd", lambda a, b: True).count_sequences()
        15
        """

        @cache
        def count(node: Subassembly) -> int:
            if len(node) == 1:
                return 1
            return sum(count(a) * count(b) for a, b in self.arcs[node])

        return count(self.root)

    def sequences(self) -> Iterator[Any]:
        """Enumerate the feasible assembly trees as nested pairs ``(tree_A, tree_B)``.

        A leaf is a part; a pair joins the two subassemblies its trees build.

        Examples
        --------
        >>> g = and_or_graph(["shell", "white", "yolk"], egg_separable)
        >>> for tree in g.sequences():
        ...     print(tree)
        ('shell', ('white', 'yolk'))
        (('shell', 'white'), 'yolk')
        """

        def trees(node: Subassembly) -> Iterator[Any]:
            if len(node) == 1:
                yield next(iter(node))
                return
            for a, b in self.arcs[node]:
                yield from itertools.product(list(trees(a)), list(trees(b)))

        yield from trees(self.root)

    def assembly_order(self, tree: Any) -> list[tuple[Subassembly, Subassembly]]:
        """One linear order of the joins of a tree (smaller subassemblies first).

        Examples
        --------
        >>> g = and_or_graph(["shell", "white", "yolk"], egg_separable)
        >>> [tuple(sorted(a | b)) for a, b in g.assembly_order(("shell", ("white", "yolk")))]
        [('white', 'yolk'), ('shell', 'white', 'yolk')]
        """
        steps: list[tuple[Subassembly, Subassembly]] = []

        def walk(t: Any) -> Subassembly:
            if isinstance(t, tuple) and len(t) == 2:
                a, b = walk(t[0]), walk(t[1])
                steps.append((a, b))
                return a | b
            return frozenset([t])

        walk(tree)
        return steps


def and_or_graph(
    parts: Iterable[Hashable],
    separable: Separable,
    *,
    stable: Callable[[Subassembly], bool] | None = None,
) -> AndOrGraph:
    """Build the and/or graph of two-handed assembly sequences (figure 7.26).

    Every subassembly reachable from the complete assembly is split in every
    way into two non-empty parts ``A`` and ``B`` with ``separable(A, B)``
    true (and, if given, ``stable`` true for both); unordered pairs are listed
    once.

    Parameters
    ----------
    parts : iterable of hashable
        Distinct part names.
    separable : callable
        ``separable(A, B) -> bool`` for disjoint frozensets of parts.
    stable : callable, optional
        ``stable(S) -> bool``: whether a subassembly holds together (e.g.
        connected); unstable subassemblies are not used.

    Returns
    -------
    AndOrGraph

    Raises
    ------
    ValidationError
        For no parts or repeated parts.

    Examples
    --------
    >>> g = and_or_graph(["shell", "white", "yolk"], egg_separable)
    >>> [sorted(a) for a, b in g.arcs[g.root]]
    [['shell'], ['shell', 'white']]
    """
    items = tuple(parts)
    if not items:
        raise ValidationError("Expected at least one part")
    if len(set(items)) != len(items):
        raise ValidationError(f"Expected distinct parts, got {items!r}")
    index = {p: i for i, p in enumerate(items)}
    arcs: dict[Subassembly, tuple[tuple[Subassembly, Subassembly], ...]] = {}

    def expand(node: Subassembly) -> None:
        if node in arcs:
            return
        members = sorted(node, key=index.__getitem__)
        found: list[tuple[Subassembly, Subassembly]] = []
        if len(members) > 1:
            first, rest = members[0], members[1:]
            for r in range(0, len(rest)):
                for combo in itertools.combinations(rest, r):
                    a = frozenset((first, *combo))
                    b = node - a
                    if stable is not None and not (stable(a) and stable(b)):
                        continue
                    if separable(a, b):
                        found.append((a, b))
        arcs[node] = tuple(found)
        for a, b in found:
            expand(a)
            expand(b)

    expand(frozenset(items))
    return AndOrGraph(items, arcs)


def egg_separable(a: Subassembly, b: Subassembly) -> bool:
    """Separability in the egg of figure 7.26 (yolk inside white inside shell).

    Any two single parts separate; the white cannot be removed from a shell
    that still holds the yolk (it surrounds the yolk).

    Examples
    --------
    >>> egg_separable(frozenset({"white"}), frozenset({"shell", "yolk"}))
    False
    """
    return frozenset({"white"}) not in (a, b) or frozenset({"shell", "yolk"}) not in (a, b)


_DRESSING_BEFORE = {
    # (inner, outer): the inner item must be on before the outer one
    ("shorts", "pants"),
    ("socks", "shoes"),
    ("shirt", "jacket"),
}


def dressing_separable(a: Subassembly, b: Subassembly) -> bool:
    """Exercise 7.19 (getting dressed) as a separability predicate, "you" being a part.

    ``A`` and ``B`` can be joined when neither contains an item that must go
    on *over* an item of the other before that one is on the body: shorts go
    under pants, socks into shoes (joining socks to shoes before the feet is
    allowed, though "less than satisfactory"), shirt under jacket.

    Examples
    --------
    >>> dressing_separable(frozenset({"you", "pants"}), frozenset({"shorts"}))
    False
    >>> dressing_separable(frozenset({"socks"}), frozenset({"shoes"}))
    True
    """
    for inner, outer in _DRESSING_BEFORE:
        for x, y in ((a, b), (b, a)):
            # an outer item already on the body cannot have its inner item added later
            if outer in x and "you" in x and inner in y:
                return False
    return True
