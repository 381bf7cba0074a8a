"""What a trained policy does, in numbers: deterministic episodes judged after training.

``evaluate`` is ``gaitforge eval`` (goals it never trained on, courses, a body that changes shape); ``bodies`` one
policy on many bodies; ``gait`` the gait measures and labels of ``gaitforge gait``; ``archive`` a MAP-Elites run's
elites judged again.  The episodes run in ``sim.episodes``, the loop the trainer's exams use too; runs are read with
``run.store.RunData``.
"""
