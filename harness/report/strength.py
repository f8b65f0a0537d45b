"""What the HTML report shows of a mutation report (`claimcheck mutate --json`, harness/audit/mutation.py): each
claim's strength on its card, each problem's in the table of problems, the whole run's on the index. The report
is read as data, from anywhere: every value is checked for its type, and the templates escape every text."""

from __future__ import annotations


def strengths_of(mutation):
    """claim id -> its entry in a mutation report (`claimcheck mutate --json`), read as data: {} without one."""
    claims = (mutation or {}).get("claims") if isinstance(mutation, dict) else None
    return {c["id"]: c for c in claims or [] if isinstance(c, dict) and isinstance(c.get("id"), str)}


def _number(value):
    return value if isinstance(value, int) and not isinstance(value, bool) and value >= 0 else 0


def strength(entry):
    """What a card says of the claim's mutants: how many slips were caught, which survived; None without data."""
    if not isinstance(entry, dict):
        return None
    listed = lambda key: [m for m in entry.get(key) or [] if isinstance(m, dict)] if isinstance(entry.get(key), list) else []
    survived, killed = listed("survived"), _number(entry.get("killed"))
    decided = killed + len(survived)
    return {"killed": killed, "decided": decided, "percent": f"{100 * killed / decided:.0f}%" if decided else None,
            "skipped": str(entry["skipped"]) if entry.get("skipped") else None,
            "equivalent": len(listed("equivalent")), "undecided": len(listed("undecided")),
            "explained": str(entry["explained"]) if entry.get("explained") else None,
            "survived": [{key: str(m.get(key) or "") for key in ("operator", "field", "what", "mutant")} for m in survived]}


def problem_strength(problem, strengths):
    """The mutants of a problem's claims caught, of those decided: None when none was decided."""
    entries = [strength(strengths.get(c["id"])) for c in problem["claims"]]
    killed, decided = (sum(e[key] for e in entries if e) for key in ("killed", "decided"))
    return {"killed": killed, "decided": decided, "percent": f"{100 * killed / decided:.0f}%"} if decided else None


def mutation_totals(mutation, strengths):
    """The index's line on the mutation analysis, or None without one."""
    if not strengths:
        return None
    entries = [e for e in map(strength, strengths.values()) if e]
    killed, decided = sum(e["killed"] for e in entries), sum(e["decided"] for e in entries)
    return {"killed": killed, "decided": decided, "percent": f"{100 * killed / decided:.1f}%" if decided else "–",
            "weak": sum(1 for e in entries if e["survived"]), "claims": sum(1 for e in entries if e["decided"]),
            "equivalent": sum(e["equivalent"] for e in entries), "seed": ((mutation.get("run") or {}).get("seed")
                                                                          if isinstance(mutation.get("run"), dict) else None)}
