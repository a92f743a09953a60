"""The published matching rules as a registry: one small function per rule.

:data:`REGISTRY` maps each rule's key to a :class:`Rule` (where the paper states it, the
paper's statement, the criterion of its verdict, the check).  :func:`rule_checks_search`
checks the rules of Section 3 on our passing designs (:mod:`.search_evidence`,
:mod:`.search_effects`, :mod:`.search`); :func:`rule_checks_sets` those of Section 4 and
the conclusions on the typical sets (:mod:`.sets_evidence`, :mod:`.sets_table`,
:mod:`.sets`).  Each check returns a :class:`RuleCheck`: key, where, the paper's
statement, our evidence and the verdict.
"""
from .registry import REGISTRY, Finding, Rule, RuleCheck, rule, run_group
from .search import rule_checks_search
from .search_evidence import SearchEvidence, condition_groups, interval_counts
from .sets import rule_checks_sets
from .sets_evidence import SetsEvidence, hunting_curve

__all__ = ["REGISTRY", "Finding", "Rule", "RuleCheck", "rule", "run_group", "SearchEvidence",
           "SetsEvidence",
           "rule_checks_search", "rule_checks_sets", "hunting_curve", "condition_groups", "interval_counts"]
