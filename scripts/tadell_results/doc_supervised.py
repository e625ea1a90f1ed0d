"""docs/supervised.md's numbers, recomputed from results/supervised/ (entries of
scripts/check_doc_numbers.py; see its docstring for the two kinds)."""
from typing import List

from tadell_results.doc_check import Quote, Results, Table

DOC = "docs/supervised.md"
METHODS = ["single_task", "ella", "tadell", "go_mtl", "tademtl", "pooled", "mean", "nearest",
           "descriptor_ridge", "constant"]


def _cell(r: Results, run: str, metric: str, phase: str, method: str, digits: int,
          own: bool = False) -> str:
    m = r.summary("supervised/" + run)["metrics"][metric]
    if phase == "learning":
        c = m["phases"]["learning"].get(method, {}).get("auc")
    else:
        c = m["zero_shot"].get(method, {}).get("reward")
    if c is None:
        return "–"
    text = "%.*f ± %.*f" % (digits, c["mean"], digits, c["se"])
    return text + " (own data)" if own and method == "single_task" else text


def _table(r: Results, run: str, header: str, columns) -> List[str]:
    lines = [header, "|" + "---|" * (header.count("|") - 1)]
    for method in METHODS:
        cells = [_cell(r, run, metric, phase, method, digits, own=i == 2)
                 for i, (metric, phase, digits) in enumerate(columns)]
        lines.append("| %s | %s |" % (method, " | ".join(cells)))
    return lines


SCHOOL_HEADER = "| method | learning EV | learning RMSE | zero-shot EV | zero-shot RMSE |"
LANDMINE_HEADER = "| method | learning AUC | learning accuracy | zero-shot AUC | zero-shot accuracy |"


def school_table(r: Results) -> List[str]:
    return _table(r, "school", SCHOOL_HEADER,
                  [("explained_variance", "learning", 3), ("rmse", "learning", 2),
                   ("explained_variance", "zero_shot", 3), ("rmse", "zero_shot", 2)])


def landmine_table(r: Results) -> List[str]:
    return _table(r, "landmine", LANDMINE_HEADER,
                  [("auc", "learning", 3), ("accuracy", "learning", 4),
                   ("auc", "zero_shot", 3), ("accuracy", "zero_shot", 4)])


def _zs(r: Results, run: str, metric: str, method: str, fmt: str = "%.2f") -> str:
    return fmt % r.summary("supervised/" + run)["metrics"][metric]["zero_shot"][method]["reward"]["mean"]


def _learn(r: Results, run: str, metric: str, method: str, fmt: str) -> str:
    return fmt % r.summary("supervised/" + run)["metrics"][metric]["phases"]["learning"][method]["auc"]["mean"]


def _sanity(r: Results, run: str, method: str) -> List[str]:
    m = r.summary("supervised/" + run)["sanity"]["methods"][method]
    return ["%.3f" % m["difference"], "%.3f" % m["sign_flip_p"]]


TABLES = [Table(DOC, SCHOOL_HEADER, school_table), Table(DOC, LANDMINE_HEADER, landmine_table)]

QUOTES = [
    Quote(DOC, r"\| zero-shot RMSE: TaDeLL / pooled / mean / nearest / descriptor_ridge \| [^|]+ \| "
          r"(\S+) / (\S+) / (\S+) / (\S+) / (\S+) \|",
          lambda r: [_zs(r, "school", "rmse", m) for m in
                     ["tadell", "pooled", "mean", "nearest", "descriptor_ridge"]]),
    Quote(DOC, r"\| zero-shot RMSE of the constant training mean \| [^|]+ \| (\S+) \|",
          lambda r: [_zs(r, "school", "rmse", "constant")]),
    Quote(DOC, r"\| learning RMSE: single_task / ELLA / TaDeLL \| [^|]+ \| (\S+) / (\S+) / (\S+) \|",
          lambda r: [_learn(r, "school", "rmse", m, "%.2f") for m in ["single_task", "ella", "tadell"]]),
    Quote(DOC, r"\| learning explained variance: single_task / ELLA / TaDeLL \| [^|]+ \| "
          r"(\S+) / (\S+) / (\S+) \|",
          lambda r: [_learn(r, "school", "explained_variance", m, "%.3f")
                     for m in ["single_task", "ella", "tadell"]]),
    Quote(DOC, r"regression the pooled and mean models are worse than it \((\S+) and (\S+), p (\S+)\)",
          lambda r: [_sanity(r, "synthetic_regression", "pooled")[0],
                     _sanity(r, "synthetic_regression", "mean")[0],
                     _sanity(r, "synthetic_regression", "mean")[1]]),
    Quote(DOC, r"our ELLA reaches a mean AUC of (\S+) ± (\S+) over 10 trials",
          lambda r: ["%.4f" % r.summary("supervised/landmine_ella")["phases"]["learning"]["ella"]["auc"][k]
                     for k in ("mean", "se")]),
]
