"""The resolve sorts side by side: for each scene, extent and technique that a results file ran
with more than one `sort`, the resolve pass and the frame under each, from that one file."""
from .cells import MISSING, Table, num
from .tables import natural

SORTS = ["network", "register", "binned"]


def sort_of(row):
    return str(row.full_knobs().get("sort", ""))


def sort_groups(run):
    """{(scene, extent, technique, other knobs): {sort: row}} for the run's entries that have a
    sort knob, only where two or more sorts were run."""
    groups = {}
    for r in run.rows:
        knobs = r.full_knobs()
        if "sort" not in knobs:
            continue
        rest = tuple(sorted((k, str(v)) for k, v in knobs.items() if k != "sort"))
        groups.setdefault((r["scene"], r["extent"], r["technique"], rest), {})[sort_of(r)] = r
    return {k: v for k, v in groups.items() if len(v) > 1}


def resolve_ms(row):
    return None if row is None or row.failed else row.passes_ms().get("resolve")


def sort_cell(row):
    if row is None:
        return MISSING
    if row.unsupported:
        return "unsupported"
    if row.failed:
        return "FAILED"
    return f"{num(resolve_ms(row), '.2f')} / {num(row.value('gpu_ms'), '.2f')}"


def best_ratio(by_sort):
    base = resolve_ms(by_sort.get("network"))
    times = [t for s, r in by_sort.items() if s != "network" for t in [resolve_ms(r)] if t]
    if not base or not times:
        return MISSING
    best = min(times)
    return f"x{base / best:.1f}"


def sort_table(run):
    """One results file's sort comparison, or None where it ran no entry with two sorts."""
    groups = sort_groups(run)
    if not groups:
        return None
    header = ["scene", "extent", "technique"] + SORTS + ["network / best"]
    rows = []
    for (scene, extent, tech, rest), by_sort in sorted(
            groups.items(), key=lambda kv: (natural(kv[0][0]), natural(kv[0][1]), kv[0][2:])):
        defaults = by_sort[next(iter(by_sort))].default_knobs()
        changed = ",".join(f"{k}={v}" for k, v in rest if str(defaults.get(k)) != v)
        rows.append([scene, extent, tech + (f" {changed}" if changed else "")] +
                    [sort_cell(by_sort.get(s)) for s in SORTS] + [best_ratio(by_sort)])
    note = ("GPU ms of the resolve pass / of the whole frame under each `sort`, and the "
            "network's resolve over the fastest other sort's. Every sort composites the same "
            "fragments in the same order (the tests hold them to the same image); only the time "
            "differs. unsupported: binned at more than one sample.")
    return Table(header, rows, align=["left"] * 3 + ["right"] * 4, note=note)
