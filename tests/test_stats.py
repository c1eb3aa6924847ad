import math

import numpy as np
import pytest
from scipy import stats as scipy_stats

from soccer_env.match import MatchResult

from experiments.stats import Tally, difference_ci, mean_ci, permutation_test, summarise


def result(home, away):
    return MatchResult("a", "b", 0, "west", 12000, (home, away))


def test_summary_counts_and_interval():
    results = [result(3, 1), result(0, 0), result(1, 2), result(4, 0)]
    s = summarise(results)
    assert (s.wins, s.ties, s.losses, s.goals_for, s.goals_against) == (2, 1, 1, 8, 3)
    assert s.record == "2-1-1" and s.mean_goal_difference == pytest.approx(1.25)
    lo, hi = scipy_stats.t.interval(0.95, 3, loc=1.25, scale=scipy_stats.sem([2, 0, -1, 4]))
    assert s.ci95 == pytest.approx((lo, hi), abs=1e-9)


def test_single_game_has_an_unbounded_interval():
    assert mean_ci([2.0]) == (2.0, (-math.inf, math.inf))
    with pytest.raises(ValueError):
        mean_ci([])


def test_permutation_test_sees_a_real_difference_and_not_a_fake_one():
    rng = np.random.default_rng(0)
    wide, narrow = rng.normal(2.0, 1.0, 30), rng.normal(1.0, 1.0, 30)
    assert permutation_test(wide, narrow) < 0.01
    p_values = [
        permutation_test(rng.normal(1.0, 1.0, 30), rng.normal(1.0, 1.0, 30), resamples=2000)
        for _ in range(40)
    ]
    assert 0.35 <= np.mean(p_values) <= 0.65  # under no difference, p-values spread evenly
    assert permutation_test(narrow, wide) > 0.9


def test_tally_streamed_matches_the_whole_series():
    rng = np.random.default_rng(3)
    scores = rng.integers(0, 9, size=(200, 2))
    tally = Tally()
    for home, away in scores:
        tally.add(result(int(home), int(away)))
    d = scores[:, 0] - scores[:, 1]
    mean, ci = mean_ci(d)
    s = tally.summary()
    assert s.games == 200 and s.goals_for == scores[:, 0].sum()
    assert s.mean_goal_difference == pytest.approx(mean) and s.ci95 == pytest.approx(ci)
    with pytest.raises(ValueError):
        Tally().summary()


def test_difference_ci_is_welchs_interval():
    rng = np.random.default_rng(4)
    a, b = rng.normal(3.0, 2.0, 25), rng.normal(1.0, 0.5, 40)
    diff, (lo, hi) = difference_ci(a, b)
    test = scipy_stats.ttest_ind(a, b, equal_var=False)
    want = test.confidence_interval(0.95)
    assert diff == pytest.approx(a.mean() - b.mean())
    assert (lo, hi) == pytest.approx((want.low, want.high), abs=1e-9)
    assert difference_ci([1.0], [2.0, 3.0])[1] == (-math.inf, math.inf)


def test_tally_is_the_same_whatever_order_the_games_finish_in():
    rng = np.random.default_rng(5)
    games = [result(int(h), int(a)) for h, a in rng.integers(0, 13, size=(97, 2))]
    summaries = set()
    for _ in range(5):
        tally = Tally()
        for k in rng.permutation(len(games)):
            tally.add(games[k])
        summaries.add(tally.summary())
    assert len(summaries) == 1
