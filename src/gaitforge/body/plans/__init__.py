"""Body plans, one module each; a module registers its ``BodyPlan`` when imported (``body.plan.get_plan``)."""
