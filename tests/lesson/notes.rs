//! The teacher's notes and plans are complete and consistent, docs/teaching.md says how a
//! teacher reaches it and opens with no build commands, the students' guide and the
//! page's table hold no answer, and the rigid torques' miss is one figure everywhere.

use flexarm::lesson::{plan, teaching_markdown, Quoted, EXPERIMENTS};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

fn read(path: &str) -> String {
    std::fs::read_to_string(format!("{ROOT}/{path}")).unwrap_or_else(|e| panic!("{path}: {e}"))
}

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

/// Every text of the notes and the plans that holds an answer.
fn answers() -> Vec<Quoted> {
    let mut out = plan::texts();
    for e in &EXPERIMENTS {
        let n = &e.notes;
        out.extend([n.predict, n.run, n.explain, n.warnings]);
        out.extend(n.misconceptions);
    }
    out
}

#[test]
fn the_students_guide_and_the_pages_table_hold_no_answer() {
    let guide = read("docs/students.md");
    let table = read("www/lesson/table.js");
    for glossed in
        ["Chord", "Modal part", "The hold", "Residual vibration", "The stop's impulse", "Replay", "Mode change"]
    {
        assert!(guide.contains(&format!("**{glossed}")), "the glossary lacks {glossed}");
    }
    let mut found = Vec::new();
    for text in answers() {
        for q in text.figures {
            // A figure with its unit, as the notes show it ("10.6 mm"), and the long
            // phrases of the worked answers.
            let shown = q.shown();
            if shown.chars().filter(char::is_ascii_digit).count() >= 2 && shown.contains(' ') && guide.contains(&shown)
            {
                found.push(format!("docs/students.md quotes {shown}"));
            }
            if table.contains(&shown) && shown.contains(' ') {
                found.push(format!("www/lesson/table.js quotes {shown}"));
            }
        }
        let phrase: String = text.shown().chars().take(60).collect();
        assert!(!table.contains(&phrase) && !guide.contains(&phrase), "an answer is out: {phrase}");
    }
    assert!(found.is_empty(), "{}", found.join("\n"));
    for word in ["What you should see", "Worked answer", "The mystery stiffness is"] {
        assert!(!guide.contains(word) && !table.contains(word), "{word}");
    }
}

#[test]
fn the_rigid_torques_miss_is_one_figure_with_one_rounding_everywhere() {
    let e = EXPERIMENTS.iter().find(|e| e.id == "rigid-miss").unwrap();
    let miss = e.notes.run.figures[0];
    assert!(e.notes.run.text.starts_with("At the defaults the rigid torques drive the tip {}"));
    let shown = miss.shown();
    for file in ["README.md", "docs/about.md", "docs/model.md"] {
        let text = read(file);
        assert!(text.contains(&shown), "{file} does not give the rigid torques' miss as {shown}");
        for other in ["about 10 mm", "by 11 mm", "about 11 mm", "10.57 mm"] {
            assert!(!text.contains(other), "{file} gives the rigid torques' miss as {other}");
        }
    }
}
