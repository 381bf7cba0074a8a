"""The curriculum advances on the pass mark after min_lesson_length episodes, and holds otherwise."""

from gaitforge.task.curriculum import SEED_LESSONS, Curriculum


def make(**kw):
    return Curriculum(list(SEED_LESSONS), **{"lesson": 1, "min_lesson_length": 10, "window": 10, **kw})


def test_seed_table():
    assert [x.distance for x in SEED_LESSONS] == [10, 15, 20, 25, 35, 55]
    assert [x.angle for x in SEED_LESSONS] == [0, 0, 5, 10, 15, 30]
    assert all(x.radius == 6 for x in SEED_LESSONS)
    assert [x.threshold for x in SEED_LESSONS[:5]] == [0, 0, 0, 10, 10]


def test_holds_until_enough_episodes_even_when_passing():
    c = make()
    assert not c.update([100.0] * 9)
    assert c.lesson == 1
    assert c.update([100.0])
    assert c.lesson == 2 and c.returns == []


def test_holds_while_below_threshold_and_uses_recent_window():
    c = make()
    assert not c.update([-50.0] * 30)
    assert c.lesson == 1
    # the window (last 10) now passes although the lesson's mean would not
    assert c.update([5.0] * 10)
    assert c.lesson == 2


def test_threshold_is_strict_and_per_lesson():
    c = make(lesson=3)  # threshold 10
    assert not c.update([10.0] * 10)  # equal is not above
    assert not c.update([9.0] * 10)
    assert c.update([11.0] * 10)
    assert c.lesson == 4


def test_last_lesson_never_advances_and_never_goes_back():
    c = make(lesson=5)
    assert not c.update([1e6] * 100)
    assert c.lesson == 5
    c = make(lesson=2)
    c.update([-1e6] * 100)
    assert c.lesson == 2


def test_state_roundtrip():
    c = make()
    c.update([1.0, -2.0])
    d = make()
    d.load_state(c.state())
    assert d.lesson == c.lesson and d.returns == c.returns and d.score() == c.score()
