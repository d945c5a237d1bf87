"""autograder: grading cases, checks, rubric and the isolated grader of the course kit."""
