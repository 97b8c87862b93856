// Exploration phase of the RoboCup Logistics League agent from the 2015 YAGI paper: once
// the referee box has announced the machines, the robot drives to each unexplored machine,
// reads its signal light, reports the machine type the light stands for, and marks the
// machine explored, until every machine is done or the phase ends. The domain (fluents,
// skills, refbox events) comes from domain.y. Run it with a backend that talks to the robot
// and the refbox, or, from the repository root, with the scripted simulation of both beside
// this file:
// `yagi run samples/rcll/exploration.y --backend sim:samples/rcll/exploration.sim.json`
// In that scenario the refbox starts the exploration phase, announces the light codes of
// T1, T5 and RECYCLE, the robot's blackboard comes online, and the refbox asks for M1, M7,
// M12 and R1. The drive to R1 fails; the lights read are, in visiting order, the T1 code,
// a misread (all BLINK, not reported) and the T5 code. So every machine ends up explored
// and two are reported, which ones depending on the seed.

@include "domain.y";

// Visits machine $M once: drive there, look at the light, report what it means.
proc explore($M)
  goto($M);
  if <$M> in robot_at then
    read_light();
    // Look the pattern up in the codes of this game; an unknown pattern (a misread light)
    // is not reported, since a wrong report costs points.
    foreach <$r, $y, $g> in light_state do
      foreach <$r, $y, $g, $t> in light_codes do
        report($M, $t);
      end for
    end for
  end if
  // One visit per machine: one we could not reach or read is not tried again.
  explored += <$M>;
end proc

proc exploration()
  // The refbox announces the machines shortly after the phase has started.
  while not (exists <_> in machines) do
    sleep_ms("1000");
  end while
  while phase == {"EXPLORATION"} and exists <_> in machines - explored do
    pick <$M> from machines - explored such
      explore($M);
    end pick
  end while
end proc

// Wait for the game to reach the exploration phase with the robot's sensors online.
while not (phase == {"EXPLORATION"} and blackboard_connected == {"true"}) do
  sleep_ms("1000");
end while
exploration();
