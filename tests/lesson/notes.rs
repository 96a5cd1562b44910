//! The teacher's notes and plans are complete and consistent, and docs/teaching.md says
//! how a teacher reaches it and opens with no build commands.

use flexarm::lesson::{plan, teaching_markdown, EXPERIMENTS};

#[test]
fn every_experiment_has_goals_level_time_answers_misconceptions_and_marking() {
    assert!(EXPERIMENTS.len() >= 8);
    for (i, e) in EXPERIMENTS.iter().enumerate() {
        assert!(EXPERIMENTS[..i].iter().all(|o| o.id != e.id), "{} twice", e.id);
        for (part, text) in [("title", e.title), ("question", e.question), ("predict", e.predict), ("run", e.run)] {
            assert!(text.len() > 10, "{}: no {part}", e.id);
        }
        let n = &e.notes;
        assert!((2..=3).contains(&n.goals.len()), "{}: {} learning goals", e.id, n.goals.len());
        assert!(n.level.len() > 10 && n.prerequisites.len() > 10, "{}: level and prerequisites", e.id);
        assert!((5..=30).contains(&n.minutes), "{}: {} minutes", e.id, n.minutes);
        for (part, text) in [("predict", n.predict), ("run", n.run), ("explain", n.explain), ("warnings", n.warnings)] {
            assert!(text.text.len() > 80, "{}: the worked answer to {part} is missing", e.id);
        }
        assert!(!n.run.figures.is_empty(), "{}: what you should see quotes no figure", e.id);
        assert!(n.misconceptions.len() >= 2, "{}: misconceptions", e.id);
        assert!(n.marking.len() >= 3, "{}: marking guidance", e.id);
    }
    assert_eq!(EXPERIMENTS.iter().filter(|e| e.mystery.is_some()).count(), 1, "one mystery experiment");
}

#[test]
fn the_lab_takes_fifty_minutes_with_three_experiments_at_their_times_and_the_demonstration_fifteen() {
    for p in [&plan::LAB, &plan::DEMO] {
        assert_eq!(p.steps.iter().map(|s| s.minutes).sum::<u32>(), p.minutes, "{}", p.title);
        for s in p.steps {
            if let Some((id, _)) = s.open {
                assert!(id.is_empty() || EXPERIMENTS.iter().any(|e| e.id == id), "{}: opens {id}", p.title);
            }
        }
    }
    assert_eq!(plan::LAB.minutes, 50);
    assert_eq!(plan::DEMO.minutes, 15);
    let run: Vec<_> = plan::LAB.steps.iter().filter_map(|s| s.experiment.map(|id| (id, s.minutes))).collect();
    assert_eq!(run.len(), 3, "three experiments in the lab");
    for (id, minutes) in run {
        let e = EXPERIMENTS.iter().find(|e| e.id == id).unwrap_or_else(|| panic!("no experiment {id}"));
        assert_eq!(minutes, e.notes.minutes, "{id}: the lab gives it the time its notes do");
    }
    assert!(plan::LAB.steps.iter().any(|s| s.who.contains("pairs")), "pair work");
    assert!(plan::LAB.steps.first().is_some_and(|s| s.what.text.contains("pre-questions")));
    let questions = plan::PRE.iter().chain(&plan::POST);
    for q in questions {
        assert!(EXPERIMENTS.iter().any(|e| e.id == q.checks), "a question checks {}", q.checks);
        assert!(q.question.text.len() > 20 && q.answer.text.len() > 20);
    }
}

#[test]
fn the_teaching_notes_say_how_a_teacher_reaches_them_and_open_with_no_build_commands() {
    let md = teaching_markdown();
    let opening = &md[..md.find("\n## ").expect("sections")];
    for way in ["Customise for class", "For teachers:", "docs/teaching.html", "students.html"] {
        assert!(opening.contains(way), "the opening does not say: {way}");
    }
    let first_lines: String = md.lines().take(60).collect::<Vec<_>>().join("\n");
    assert!(!first_lines.contains("cargo"), "the notes open with a developer's command");
}
