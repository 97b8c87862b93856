// RoboCup Logistics League (RCLL) domain shared by the agent programs exploration.y and
// production.y, after the agent of the 2015 YAGI paper (Ferrein, Steinbauer et al.): the
// pucks and places of the arena, the robot's skills (called through the Fawkes behaviour
// engine), and the referee box (refbox) messages as exogenous events. This file is not a
// program of its own; it is pulled in with `@include "domain.y";` by exploration.y and
// production.y (see their headers for the run commands).
// sample: include-only

// yagi-lint: disable-file unused-relation unused-action unused-event effect-unmentioned-relation -- a library shared by exploration.y and production.y: each agent uses only part of it

// ---------------------------------------------------------------------------------------
// World state
// ---------------------------------------------------------------------------------------

// Where each puck lies. Places are the 24 production machines, the two recycling machines,
// the input storage (raw material) and the delivery gate. A puck the robot carries lies
// nowhere: see `holding`.
fluent is_at[{"Pk1", ..., "Pk20"}][{"M1", ..., "M24", "R1", "R2", "Ins1", "Del1"}];

// What each puck has become: raw material S0, intermediates S1/S2, products P1 to P3.
fluent puck_state[{"Pk1", ..., "Pk20"}][{"S0", "S1", "S2", "P1", "P2", "P3"}];

// The puck in the robot's gripper (at most one).
fluent holding[{"Pk1", ..., "Pk20"}];

// Where the robot stands; empty while it is between places or after a failed drive.
fluent robot_at[{"M1", ..., "M24", "R1", "R2", "Ins1", "Del1"}];

// Game phase, as the refbox announces it.
fluent phase[{"PRE_GAME", "SETUP", "EXPLORATION", "PRODUCTION", "POST_GAME"}];

// Whether the robot's blackboard (the sensor data of Fawkes) can be read.
fluent blackboard_connected[{"true", "false"}];

// The signal light of the machine in front of the robot: red, yellow, green lamp.
fluent light_state[{"ON", "OFF", "BLINK"}][{"ON", "OFF", "BLINK"}][{"ON", "OFF", "BLINK"}];

// Exploration: the machines the refbox asks us to explore, and those we have visited.
fluent machines[{"M1", ..., "M24", "R1", "R2"}];
fluent explored[{"M1", ..., "M24", "R1", "R2"}];

// Which light pattern (red, yellow, green) stands for which machine type in this game.
fluent light_codes[{"ON", "OFF", "BLINK"}][{"ON", "OFF", "BLINK"}][{"ON", "OFF", "BLINK"}]
  [{"T1", ..., "T5", "RECYCLE"}];

// The type of each machine, from our own exploration or from the refbox.
fluent machine_types[{"M1", ..., "M24", "R1", "R2"}][{"T1", ..., "T5", "RECYCLE"}];

// The machine types that turn a single puck into something else (type, input, output).
// T2 to T4 need several inputs and are not used by this agent.
fact recipe[{"T1", ..., "T5", "RECYCLE"}][{"S0", "S1", "S2", "P1", "P2", "P3"}]
  [{"S0", "S1", "S2", "P1", "P2", "P3"}];

// Puck states the delivery gate accepts.
fact deliverable[{"S0", "S1", "S2", "P1", "P2", "P3"}];

// ---------------------------------------------------------------------------------------
// Actions
// ---------------------------------------------------------------------------------------

// Waits; the robot idles while the world (the refbox) moves on.
action sleep_ms($ms)
signal: "sleep_ms " + $ms;
end action

// Drives to a place with the ppgoto skill and waits for the skill's final status.
action goto($place) external ($status)
effect:
  if $status == "FINAL" then
    robot_at = {<$place>};
  else
    // The skill failed; we do not know where we stopped.
    robot_at = {};
  end if
signal: "skill-exec-wait ppgoto{place='" + $place + "'}";
end action

// Reads the signal light in front of the robot from the blackboard.
action read_light() external ($red, $yellow, $green)
precondition: blackboard_connected == {<"true">};
effect: light_state = {<$red, $yellow, $green>};
signal: "bb-read RobotinoLightInterface::Light determined";
end action

// Tells the refbox which type we think the machine in front of us has.
action report($M, $type)
precondition: <$M> in robot_at;
effect: machine_types += <$M, $type>;
signal: "refbox-send MachineReport{name='" + $M + "', type='" + $type + "'}";
end action

// Takes a raw puck from the input storage.
action take_puck($p)
precondition: robot_at == {"Ins1"} and <$p, "Ins1"> in is_at and holding == {};
effect:
  is_at -= <$p, "Ins1">;
  holding += <$p>;
signal: "skill-exec-wait fetch_puck{place='Ins1'}";
end action

// Puts the carried puck into the machine's input.
action load_machine($M)
precondition: robot_at == {<$M>} and exists <_> in holding
  and not (exists <_, $M> in is_at);
effect:
  foreach <$p> in holding do
    is_at += <$p, $M>;
  end for
  holding = {};
signal: "skill-exec-wait put_puck{place='" + $M + "'}";
end action

// Takes the puck back out of the machine. A green light (and only a green light) means the
// machine has transformed it according to its recipe.
action unload_machine($M)
precondition: robot_at == {<$M>} and holding == {} and exists <_, $M> in is_at;
effect:
  foreach <$p, $M> in is_at do
    is_at -= <$p, $M>;
    holding += <$p>;
    if light_state == {<"OFF", "OFF", "ON">} then
      foreach <$M, $type> in machine_types do
        foreach <$p, $raw> in puck_state do
          foreach <$type, $raw, $product> in recipe do
            puck_state -= <$p, $raw>;
            puck_state += <$p, $product>;
          end for
        end for
      end for
    end if
  end for
signal: "skill-exec-wait get_produced{place='" + $M + "'}";
end action

// Hands a product over at the delivery gate.
action deliver_puck($p)
precondition: robot_at == {"Del1"} and <$p> in holding
  and exists <$p, $s> in puck_state such <$s> in deliverable;
effect:
  holding -= <$p>;
  is_at += <$p, "Del1">;
signal: "skill-exec-wait deliver{place='Del1'}";
end action

// ---------------------------------------------------------------------------------------
// Refbox and robot events
// ---------------------------------------------------------------------------------------

exogenous-event phase_changed($p)
  phase = {<$p>};
end exogenous-event

// Exploration info: a machine we have to explore.
exogenous-event machine_to_explore($m)
  machines += <$m>;
end exogenous-event

// Exploration info: the light pattern of a machine type.
exogenous-event light_code_announced($type, $red, $yellow, $green)
  light_codes += <$red, $yellow, $green, $type>;
end exogenous-event

// Machine info (production phase): the true type of a machine. The refbox's word replaces
// whatever we reported.
exogenous-event machine_announced($m, $t)
  machine_types -= {<$m, _>};
  machine_types += <$m, $t>;
end exogenous-event

exogenous-event blackboard_status($connected)
  blackboard_connected = {<$connected>};
end exogenous-event

// ---------------------------------------------------------------------------------------
// Initial state
// ---------------------------------------------------------------------------------------

recipe = {<"T1", "S0", "S1">, <"T5", "S0", "P3">};
deliverable = {"P1", "P2", "P3"};

phase = {"PRE_GAME"};
blackboard_connected = {"false"};
// Every puck starts as raw material in the input storage.
is_at = {<_, "Ins1">};
puck_state = {<_, "S0">};
