"""The curriculum advances on the pass mark after min_lesson_length episodes, and holds otherwise."""

from gaitforge.task.curriculum import SEED_LESSONS, Curriculum


def make(**kw):
    return Curriculum(list(SEED_LESSONS), **{"lesson": 1, "min_lesson_length": 10, "window": 10, "metric": "return", **kw})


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


def arrivals(**kw):
    from gaitforge.task.curriculum import WALK_LESSONS

    return Curriculum(list(WALK_LESSONS), **{"lesson": 0, "min_lesson_length": 10, "window": 10,
                                              "metric": "arrivals", **kw})


def test_an_exam_is_due_only_below_the_mark_from_exam_from_with_a_full_window():
    c = arrivals()
    assert not c.exam_due(0.5)  # no episode yet
    c.update([0.0] * 9, [True] * 5 + [False] * 4)
    assert not c.exam_due(0.5)  # 9 < min_lesson_length
    c.update([0.0], [False])
    assert c.score() == 0.5 and c.exam_due(0.5) and not c.exam_due(0.6)
    c.update([0.0] * 10, [True] * 7 + [False] * 3)
    assert c.lesson == 0 and c.exam_due(0.5)  # 0.7 < 0.8: not passed on training
    assert not arrivals(metric="return").exam_due(0.0)  # the seed's metric has no exams


def test_an_exam_passes_at_the_mark_and_starts_the_next_lesson_afresh():
    c = arrivals()
    c.update([0.0] * 10, [True] * 6 + [False] * 4)
    assert not c.pass_exam(0.75) and c.lesson == 0 and len(c.returns) == 10
    assert c.pass_exam(0.8) and c.lesson == 1 and c.returns == []
    c.lesson = len(c.lessons) - 1
    assert not c.pass_exam(1.0) and not c.exam_due(0.0)  # the last lesson has no mark


def test_the_judged_bodies_are_the_best_share_by_fitness_in_population_order():
    import numpy as np

    from gaitforge.task.curriculum import CurriculumConfig

    fit = np.array([3.0, 9.0, 1.0, 9.0, 5.0, 0.0, 7.0, 2.0, 8.0, 4.0])
    assert CurriculumConfig().judged(fit) == list(range(10))  # the default judges every body
    assert CurriculumConfig(judged_share=0.3).judged(fit) == [1, 3, 8]  # 9, 9 (tie: both), 8
    assert CurriculumConfig(judged_share=0.01).judged(fit) == [1]  # at least one; a tie goes to the earlier
    assert CurriculumConfig(judged_share=0.3).judged(np.array([np.nan, 1.0, 2.0])) == [2]  # nan is never best
