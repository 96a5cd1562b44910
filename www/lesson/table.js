// The experiments of the page's menu and the mystery entry's mask, written from
// src/lesson/ by `cargo test --test lesson -- --ignored write_teaching`: edit them there.

/** The bytes (as text) a link's `mystery` entry is XOR-ed with before base64url. */
export const MYSTERY_MASK = "flexarm lesson";

/** Every experiment, in the order of the menu. */
export const EXPERIMENTS = Object.freeze([
  {
    "id": "flexible-effect",
    "title": "The flexible effect and where it grows",
    "question": "How much does the flexibility of link 2 change the joint torques, and how does the change grow as the beam gets softer?",
    "view": "flexible",
    "link": "view=flexible&exp=flexible-effect&lock=ks,duration&range.ei2=0.5,10",
    "settings": [],
    "mystery": null,
    "predict": "If the flexural rigidity EI is halved, does the largest deflection double, grow less than that, or grow more? And the flexible part of the torque τ2?",
    "run": "Move \"Link 2 flexural rigidity EI\" from 10 down to 0.5 N m². At a few values write down \"Largest deflection\" and \"Peak |tau2 - tau2 rigid|\", and look at when in the motion the flexible part of the torques is largest.",
    "explain": "Why does the deflection grow about as 1/EI? What loads the beam, and why is the flexible part of τ2 largest where it is?",
    "lock": [
      "ks",
      "duration"
    ],
    "hide": [],
    "controls": [
      "ei2"
    ],
    "asks": [
      "max_abs_w",
      "peak_abs_flex_tau2"
    ],
    "readings": [
      "EI = 10 N m²",
      "EI = 5 N m²",
      "EI = 2.45 N m²",
      "EI = 1 N m²",
      "EI = 0.5 N m²"
    ]
  },
  {
    "id": "stop-vibration",
    "title": "How long must the motion take?",
    "question": "When the arm stops, the beam keeps vibrating. How long must the motion take for this residual vibration to stay small?",
    "view": "flexible",
    "link": "view=flexible&dwell=1&exp=stop-vibration&lock=ei2,dwell,joint_profile&range.duration=0.5,10",
    "settings": [
      [
        "dwell",
        "1"
      ]
    ],
    "mystery": null,
    "predict": "The beam's first mode vibrates several times a second. If the motion takes 1 s instead of 5 s, how much larger do you expect the vibration after the stop to be: five times, a hundred times, more?",
    "run": "The shaded part of the time plots is a 1 s hold after the motion. Set \"Duration T\" to 0.5, 1, 2 and 5 s and read \"Residual vibration\" each time; watch the deflection at mid-span in the hold.",
    "explain": "Why does a slower motion leave so much less vibration? Compare the duration with the period of the first mode.",
    "lock": [
      "dwell",
      "ei2",
      "joint_profile"
    ],
    "hide": [],
    "controls": [
      "duration"
    ],
    "asks": [
      "residual_vibration"
    ],
    "readings": [
      "T = 0.5 s",
      "T = 1 s",
      "T = 2 s",
      "T = 5 s"
    ]
  },
  {
    "id": "joint-profile",
    "title": "Which joint profile excites the beam least?",
    "question": "The arm can follow a sine (cycloidal), a polynomial (quintic), a Gaussian velocity or a septic profile between the same two points in the same time. Which one leaves the beam vibrating least?",
    "view": "compare",
    "link": "view=compare&duration=1&dwell=1&compare=joint_profile&exp=joint-profile&lock=dwell&range.duration=0.5,5",
    "settings": [
      [
        "duration",
        "1"
      ],
      [
        "dwell",
        "1"
      ]
    ],
    "mystery": null,
    "predict": "Sketch the four velocity profiles. Which has the gentlest start and stop, and which do you expect to leave the least vibration after the stop?",
    "run": "The compare view runs the four joint profiles of a 1 s motion with a 1 s hold. Read the \"residual vibration\" column and the peak torques |tau1| and |tau2|, and look at the torques at the stop and the deflection in the hold. Then set \"Duration T\" to 2 s and read them again.",
    "explain": "What feature of a profile decides how much vibration it leaves: its peak acceleration, or how abruptly its acceleration starts and stops? What does the septic profile do at its ends that the others do not?",
    "lock": [
      "dwell"
    ],
    "hide": [],
    "controls": [
      "duration"
    ],
    "asks": [
      "residual_vibration",
      "peak_abs_tau1",
      "peak_abs_tau2"
    ],
    "readings": [
      "sine, T = 1 s",
      "polynomial, T = 1 s",
      "gaussian, T = 1 s",
      "septic, T = 1 s",
      "sine, T = 2 s",
      "polynomial, T = 2 s",
      "gaussian, T = 2 s",
      "septic, T = 2 s"
    ]
  },
  {
    "id": "paper-torques",
    "title": "Do the paper's printed torques hold the arm on the surface?",
    "question": "The paper prints equations for the torques. If a motor applied exactly those torques, would the tip follow the planned path along the surface?",
    "view": "paper",
    "link": "formulation=paper&replay=flexible&exp=paper-torques&lock=replay",
    "settings": [
      [
        "formulation",
        "paper"
      ],
      [
        "replay",
        "flexible"
      ]
    ],
    "mystery": null,
    "predict": "The replay drives a second model of the same arm, a forward model that this project builds on the same small-deflection assumptions (docs/model.md §11), with the computed torques and shows how far the tip strays from the plan: its verdict is relative to that model, not to a real arm. What do you expect for the paper's printed equations, and for the consistent ones?",
    "run": "Read the replay's sentence and its tip-error chart with formulation \"paper\", then switch \"Formulation\" to \"consistent\" and read them again. Press Play and watch the replayed arm in the scene.",
    "explain": "The printed contact torque gives the surface spring the wrong sign and counts the payload's inertia twice (docs/model.md §7). Why does a wrong sign of the spring push the tip away from the surface instead of pressing it on?",
    "lock": [
      "replay"
    ],
    "hide": [],
    "controls": [
      "formulation"
    ],
    "asks": [
      "replay"
    ],
    "readings": [
      "formulation paper",
      "formulation consistent"
    ]
  },
  {
    "id": "rigid-miss",
    "title": "How far do the rigid torques miss?",
    "question": "A controller designer who treats link 2 as rigid computes simpler torques. How far off the path would those torques drive the real, flexible arm?",
    "view": "paper",
    "link": "replay=rigid&exp=rigid-miss&lock=formulation,replay&range.ei2=1,10",
    "settings": [
      [
        "replay",
        "rigid"
      ]
    ],
    "mystery": null,
    "predict": "The rigid torques leave the beam's deflection out, and their peaks differ only slightly from the flexible torques' (compare \"Peak |tau2 - tau2 rigid|\" in the Flexible effect view with \"Peak |tau2|\"). The replay drives this project's forward model of the flexible arm (docs/model.md §11) with them. Do you expect the tip to miss the path by micrometres, millimetres or centimetres?",
    "run": "Read the replay's sentence with the rigid torques replayed. Then set \"Hub 2 inertia / I2\" (among this experiment's controls) from 10 to 1 and read it again. Press Reset, set \"Link 2 flexural rigidity EI\" to 5 N m², about twice the paper's, and read it a third time.",
    "explain": "Why does a small error in the torques become a large error at the tip? Which part of the arm does the missing torque act on (think of what the hub of motor 2 is clamped to)?",
    "lock": [
      "replay",
      "formulation"
    ],
    "hide": [],
    "controls": [
      "ei2",
      "hub2_factor"
    ],
    "asks": [
      "replay"
    ],
    "readings": [
      "EI = 2.45 N m², hub 2 = 10 I2",
      "EI = 2.45 N m², hub 2 = 1 I2",
      "EI = 5 N m², hub 2 = 10 I2"
    ]
  },
  {
    "id": "contact-force",
    "title": "The contact spring and the force at the end of the rotation",
    "question": "The surface turns from 120° to 150° while the arm moves (the paper's Figs 5a to 5d). What does the rotation do to the contact force, and does it matter how the surface turns?",
    "view": "compare",
    "link": "view=compare&exp=contact-force&lock=joint_profile,surface.alpha_start,surface.alpha_end&range.ks=5,40",
    "settings": [],
    "mystery": null,
    "predict": "The arm's path is planned on the surface at rest. When the surface turns into that path, does the contact force rise, fall or stay? Which of the four rotation profiles do you expect to end with the largest force?",
    "run": "The compare view overlays the five surface profiles with the sine joint motion (stationary is the paper's Fig. 4, the others Figs 5a to 5d). Read the peak forces, then move \"Contact stiffness ks\" to 20 N/m and read them again. Last, set \"Planning\" to \"track\" and read them once more.",
    "explain": "Why do all four rotating profiles end at the same force, and why does the force scale with ks? How far inside the surface must the tip be for that force (the Paper view gives \"Peak penetration\")? What does that say about the spring model of the contact?",
    "lock": [
      "joint_profile",
      "surface.alpha_start",
      "surface.alpha_end"
    ],
    "hide": [],
    "controls": [
      "ks",
      "planning"
    ],
    "asks": [
      "peak_fn"
    ],
    "readings": [
      "stationary, ks = 10 N/m",
      "sine, ks = 10 N/m",
      "parabolic, ks = 10 N/m",
      "sine, ks = 20 N/m",
      "sine, ks = 20 N/m, planning track"
    ]
  },
  {
    "id": "modes",
    "title": "How many modes are enough?",
    "question": "The beam's motion is a sum of mode shapes; the page computes a few of them. How many are needed before the torques stop changing?",
    "view": "flexible",
    "link": "view=flexible&modes=1&exp=modes&lock=ei2,duration&range.modes=1,8",
    "settings": [
      [
        "modes",
        "1"
      ]
    ],
    "mystery": null,
    "predict": "Each mode added is stiffer and faster than the last. Do you expect the flexible part of the torques to change much from 1 to 2 modes? From 3 to 6?",
    "run": "Step \"Number of modes\" from 1 to 8. Each time read \"Peak |tau2 - tau2 rigid|\" and \"Mode change\", the change of the torques when the highest mode is dropped.",
    "explain": "Why do the higher modes matter so little here? Which part of the deflection do the modes carry at all (look at the modal part of the mid-span deflection)? \"Mode change\" compares the change with the whole torque: how large is it against the flexible part alone?",
    "lock": [
      "ei2",
      "duration"
    ],
    "hide": [],
    "controls": [
      "modes"
    ],
    "asks": [
      "peak_abs_flex_tau2",
      "mode_change"
    ],
    "readings": [
      "1 mode",
      "2 modes",
      "3 modes",
      "4 modes",
      "6 modes",
      "8 modes"
    ]
  },
  {
    "id": "mystery-stiffness",
    "title": "A mystery stiffness",
    "question": "The contact stiffness ks of this surface is hidden. Find it from the force plot.",
    "view": "paper",
    "link": "exp=mystery-stiffness&lock=ei2,path.preload_depth&mystery=DR9YSVQ",
    "settings": [],
    "mystery": [
      "ks",
      "15"
    ],
    "predict": "The planned tip lies d = 2 cm inside the surface at rest, and the contact is a spring F = ks × (penetration). What force do you expect at t = 0 if ks were 10 N/m? How would you read ks off the force plot?",
    "run": "Read the normal force fn at t = 0 on the contact force chart (move the time cursor to the start, or read the chart's table). Compare it with \"Peak penetration\" and with the preload depth d.",
    "explain": "The link bends under the contact force. Why does the estimate fn(0) / d still give ks exactly? (Think of how the model places the tip: θ2 is the angle of the chord from joint 2 to the tip.)",
    "lock": [
      "path.preload_depth",
      "ei2"
    ],
    "hide": [],
    "controls": [],
    "asks": [
      "fn_start",
      "peak_penetration"
    ],
    "readings": [
      "the mystery link"
    ]
  }
]);
