//! The parts of docs/teaching.md that describe the page rather than an experiment: how
//! a teacher reaches the notes, the room (projector, embedding, the offline file), the
//! accessibility features and how a student uses them, the lesson's link entries, and
//! how the file itself is made. They quote no computed figure.

/// The opening: what the notes are and how a teacher reaches them.
pub const OPENING: &str = "# Teaching with flexarm

flexarm computes how a two-link arm with a flexible second link moves while its tip presses
on a turning surface ([docs/model.md](model.html) gives the whole model). These notes are for the teacher: eight experiments
with their learning goals, worked answers, misconceptions and marking guidance, two lesson
plans, pre- and post-questions, and advice for the room. Students never see them: an
experiment's panel on the page shows its question and prompts, a Print worksheet button and
a link to [how to read the page](students.html), the students' guide, which holds no
answers.

**How a teacher reaches these notes**: from **Customise for class** (beside \"Copy link\"),
from the **Experiments** menu, whose last entry is \"For teachers: the lesson plans, the
answers and what to expect\", from the page's footer (\"For teachers\"), or directly at
`docs/teaching.html` beside the page. A student's link never leads here.

A lesson is one link: the link holds the whole setup (the parameters, the view, and which
controls a class may move), so a teacher hands out one link, or a worksheet with the link
as text and as a QR code, and every student opens the same experiment.
";

/// Using the page in class: the experiments, Customise, the locks, the mystery.
pub const IN_CLASS: &str = "## Using it in class

- **Experiments**: the menu beside \"Paper case\" opens each experiment below: its
  question and prompts beside the plots, and a **Print worksheet** button that prints one
  or two A4 pages (title, question, prompts with space for the answers, the link as text
  and as a QR code, the current plots). The browser's own print gives the same pages.
- **Customise for class** (beside \"Copy link\") writes a link of the page as it is,
  with the teacher's choices: which views show and which opens first; for each control
  shown, locked (its value shown, but not movable by mouse, keyboard or the link) or
  hidden; narrower slider ranges (within each parameter's own limits); a mystery
  parameter; whether the page starts playing; the projector theme; and the embedded
  mode with its `<iframe>` snippet. It previews the link as it changes.
- **Locks stay**: a student's Copy link carries the same locks, Reset goes back to the
  lesson's start (not to the page's defaults), and presets, the sweep's click and a link
  edited by hand leave locked and hidden values as they are (an edited entry for them is
  listed in the notice). \"Open the page without the lesson\" leaves the lesson.
- **The mystery parameter** is used by the solver but shown nowhere: not by its
  control, in the readouts, chart captions, exports (CSV and JSON leave it out and say
  so), the About panel or the notice; it cannot be swept. Students infer it from the
  plots. Its value is **obscured, not secret**: the link carries it XOR-ed with a fixed
  pattern in base64url, so reading the URL does not give it away at a glance, but anyone
  who decodes it, or reads this page's source, finds it. Use it for exercises, not for
  marked tests.
- **The offline file** (`flexarm-offline.html`, one file that opens from disk) loses
  the link's `#...` when it is sent by mail or messenger: paste the link, or just the
  part after `#`, into its **Open a link** field.
";

/// The room: the projector, embedding, and the accessibility features.
pub const ROOM: &str = "## For the room

### On a projector

- **Theme**: add `theme=projector` to a link, or tick \"Projector: high contrast, thick
  lines, large text\" in Customise for class. The page's text is then 20 px, black on
  white with darker borders, every chart line at least 3 px wide and the charts' text 1.3
  times its size. Use it for anything shown to a room.
- **Size**: a lecture-hall projector is often 1024 × 768 or 1280 × 720. Make the browser
  full screen (F11) and zoom with Ctrl + and Ctrl − rather than the projector's own
  scaling: the page lays itself out again for the width it gets and draws its charts
  afresh at their new size.
- **What to hide**: a demonstration needs one or two views and a few controls. In
  Customise for class, untick the views you will not use (`views=paper,flexible`), hide the
  controls that would distract (`hide=steps,modes,beam_points`) and lock the ones the
  class must not move; the experiments' own links already lock what their question needs.
  Open the Experiments menu and the About panel only when you mean to show them.

### Embedded in a course page

`embed=1` (Customise for class: \"embedded in a course page\") is for an `<iframe>` in
Moodle, Canvas or a similar site; Customise writes the snippet, 800 × 500. Embedded, the
page leaves out its header, footer and About panel, the Experiments menu and the Customise
button, and opens every link in a new tab; the experiment's panel, with its prompts, its
Print worksheet and its link to the students' guide, stays.

### Accessibility: how a student uses it

- **Keys**: every control is reached with Tab; `?` or the **Keys** button lists every key.
  Sliders move with the arrow keys, Page Up and Page Down for larger steps, Home and End for
  the ends; the view tabs with ← and →; the time slider moves the cursor, and once it stops
  the charts' values at that time are read out. Enter or Space plays the motion. The
  single-key shortcuts (`?` and `l`) can be turned off in the list of keys, so that they do
  not take keys a screen reader or speech input needs.
- **Charts in words and tables**: every chart has a description in words for a screen
  reader (what it shows, each curve's extremes, where it changes sign, its vibration in a
  hold), and its **Table** switch shows its numbers
  as a table under it, to read or to copy. The figures beside the charts are text.
- **Listen**: a time chart's **Listen** button plays it as sound: the pitch follows the
  value, time runs from left to right, and a click marks where a curve crosses zero. \"Listen
  to each series in\" sets 2 to 5 s per series; `l` listens to the chart last used, Escape
  stops. A student who cannot see the chart can hear where the torque peaks and where it
  changes sign.
- **Reduced motion**: with the system's reduced-motion setting on, the page has no
  transitions or animations, and nothing moves until Play is pressed. A link with `play=1`
  starts playing by itself: leave it out for a class with students who need reduced motion.
- **Contrast and size**: the projector theme also serves a student with low vision, and the
  page follows the browser's zoom.
";

/// The link's entries a lesson uses.
pub const ENTRIES: &str = "## The link's entries for a lesson

| entry | example | what it does |
|---|---|---|
| `view` | `view=flexible` | the view opened first |
| `views` | `views=paper,flexible` | the tabs shown (the others are not) |
| `lock` | `lock=ks,ei2` | controls shown but fixed |
| `hide` | `hide=modes,steps` | controls not shown (and fixed) |
| `range.KEY` | `range.ks=5,20` | a narrower slider, in the control's unit, within the parameter's limits |
| `mystery` | `mystery=DQ...` | a hidden parameter and its value, scrambled |
| `play` | `play=1` | start playing (`t` is the time it starts from) |
| `theme` | `theme=projector` | high contrast for a projector |
| `embed` | `embed=1` | no header or footer, for an iframe |
| `exp` | `exp=modes` | the experiment whose question and prompts the page shows |

An entry the page cannot use (an unknown view or key, a range outside the parameter's
limits) is listed in the notice at the top of the page; the rest of the link is used.
";

/// How the experiments' notes are laid out.
pub const EXPERIMENTS_INTRO: &str = "## Experiments

Each experiment gives its link, its level and time, its learning goals, the prompts the
class sees, a worked answer to each prompt with the physics and the figures, the
misconceptions to expect, what a full answer contains, and the warnings the page raises at
each setting the Run prompt names. Every figure is what the page computes for that setting;
a test recomputes each whenever the model changes. The times are for a pair of students
who have the page open.
";

/// The closing note, for whoever maintains the file.
pub const DEVELOPERS: &str = "## For developers: how this file is made

This file is written from `src/lesson/` (the experiments, the plans and the paper's
figures); `cargo test --test lesson -- --ignored write_teaching` writes it again, and
`tests/lesson.rs` recomputes every figure it quotes with the solver, fits the scaling laws
it states, and checks the warnings each experiment's settings raise.
";
