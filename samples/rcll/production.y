// Production phase of the RoboCup Logistics League agent from the 2015 YAGI paper: while
// the referee box keeps the game in the production phase and raw material is left, the
// robot fetches a raw puck (S0) from the input storage, has a T5 machine turn it into a P3
// product, and delivers the product at the delivery gate. The domain (fluents, skills,
// refbox events) comes from domain.y. Run it with a backend that talks to the robot and
// the refbox, or, from the repository root, with the scripted simulation of both beside
// this file:
// `yagi run samples/rcll/production.y --backend sim:samples/rcll/production.sim.json`
// In that scenario the refbox starts the production phase, the blackboard comes online, the
// refbox announces M3 as T5 (and M5 as T1); the first drive to M3 fails and is retried, the
// first product needs two yellow lights before the green one, the second puck is rejected
// once (red) and fed again, and the game ends (POST_GAME) right after the third delivery,
// which ends the loop with three P3 products at the delivery gate.

@include "domain.y";

// Drives to $place, retrying the skill until the robot has arrived.
proc drive_to($place)
  goto($place);
  while not (robot_at == {<$place>}) do
    goto($place);
  end while
end proc

// Gets a raw puck, unless the robot still carries one that a machine rejected.
proc fetch_raw_material()
  if holding == {} then
    drive_to("Ins1");
    pick <$p, "Ins1"> from is_at such
      take_puck($p);
    end pick
  end if
end proc

// Feeds the carried puck to machine $M and takes it back when the machine is done.
proc produce($M)
  drive_to($M);
  load_machine($M);
  // Yellow: the machine is still working.
  read_light();
  while light_state == {<"OFF", "ON", "OFF">} do
    sleep_ms("1000");
    read_light();
  end while
  // Green: the product is ready. Any other light: the machine rejected the puck, and we
  // take it back unchanged to try again.
  unload_machine($M);
end proc

// Delivers the carried puck if it is a product.
proc deliver()
  if exists <$p> in holding such exists <$p, $s> in puck_state such <$s> in deliverable then
    drive_to("Del1");
    pick <$p> from holding such
      deliver_puck($p);
    end pick
  end if
end proc

proc production()
  // The refbox reveals the machine types when production starts.
  while not (<_, "T5"> in machine_types) do
    sleep_ms("1000");
  end while
  while phase == {"PRODUCTION"} and (<_, "Ins1"> in is_at or holding != {}) do
    fetch_raw_material();
    // A T5 machine makes a P3 from a single S0: the shortest production chain.
    pick <$M, "T5"> from machine_types such
      produce($M);
    end pick
    deliver();
  end while
end proc

// Exploration is the job of exploration.y; this agent waits for production.
while not (phase == {"PRODUCTION"} and blackboard_connected == {"true"}) do
  sleep_ms("1000");
end while
production();
