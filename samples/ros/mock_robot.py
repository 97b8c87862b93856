#!/usr/bin/env python3
"""A mock delivery robot for samples/ros/delivery.y, as a ROS 1 node (rospy).

It offers what delivery.ros.json expects of a robot, and records everything it is asked to
do, one line each, in the log file (--log):

  ready                     the node is up (services advertised, topics connected)
  battery                   /robot/battery (std_srvs/Trigger) was called; it answers
                            message '{"level": "87"}', then publishes the orders
  goal X Y                  a geometry_msgs/Pose2D arrived on /robot/goal; it answers on
                            /robot/arrived with data '{"room": NAME}' (the room at X, Y)
  say TEXT                  a std_msgs/String arrived on /robot/say
  dock                      /robot/dock (std_srvs/Trigger) was called; it answers success
  order ITEM ROOM           it published an order on /robot/orders (data '{"item", "room"}')
  bump X Y                  it published a geometry_msgs/Point on /robot/bumper (first goal)
  shift over                it published std_msgs/Empty on /robot/shift_over (after the
                            last order was handed over)

For the failure tests some goals misbehave: x = 99 is never answered, x = 98 is answered
without the key "room", x = 97 with text that is not JSON. /robot/slow never answers in time,
/robot/refuse answers success = false.

Usage: mock_robot.py --log FILE [--orders coffee:office,tea:lab]
"""

import argparse
import json
import threading
import time

import rospy
from geometry_msgs.msg import Point, Pose2D
from std_msgs.msg import Empty, String
from std_srvs.srv import Trigger, TriggerResponse

ROOMS = {(0.0, 0.0): "dock", (4.0, 1.5): "kitchen", (2.0, 3.5): "office", (-3.0, 2.0): "lab"}


class MockRobot:
    def __init__(self, log_path, orders):
        self.log_file = open(log_path, "a", encoding="utf-8")
        self.lock = threading.Lock()
        self.orders = orders
        self.handed_over = 0
        self.bumped = False
        self.arrived = rospy.Publisher("/robot/arrived", String, queue_size=10)
        self.order_topic = rospy.Publisher("/robot/orders", String, queue_size=10)
        self.bumper = rospy.Publisher("/robot/bumper", Point, queue_size=10)
        self.shift_over = rospy.Publisher("/robot/shift_over", Empty, queue_size=10)
        rospy.Subscriber("/robot/goal", Pose2D, self.on_goal)
        rospy.Subscriber("/robot/say", String, self.on_say)
        rospy.Service("/robot/battery", Trigger, self.on_battery)
        rospy.Service("/robot/dock", Trigger, self.on_dock)
        rospy.Service("/robot/slow", Trigger, self.on_slow)
        rospy.Service("/robot/refuse", Trigger, self.on_refuse)
        self.log("ready")

    def log(self, line):
        with self.lock:
            self.log_file.write(line + "\n")
            self.log_file.flush()

    @staticmethod
    def publish_when_connected(publisher, message, seconds=5.0):
        """Waits for yagi's subscription to connect (so the message is not lost), publishes."""
        deadline = time.monotonic() + seconds
        while publisher.get_num_connections() == 0 and time.monotonic() < deadline:
            time.sleep(0.02)
        publisher.publish(message)

    def send_orders(self):
        for item, room in self.orders:
            self.publish_when_connected(self.order_topic,
                                        String(json.dumps({"item": item, "room": room})))
            self.log(f"order {item} {room}")

    def on_battery(self, _request):
        self.log("battery")
        threading.Thread(target=self.send_orders, daemon=True).start()
        return TriggerResponse(success=True, message=json.dumps({"level": "87"}))

    def on_dock(self, _request):
        self.log("dock")
        return TriggerResponse(success=True, message="docked")

    def on_slow(self, _request):
        self.log("slow")
        time.sleep(30)
        return TriggerResponse(success=True, message="too late")

    def on_refuse(self, _request):
        self.log("refuse")
        return TriggerResponse(success=False, message="the dock is blocked")

    def on_goal(self, goal):
        self.log(f"goal {goal.x:g} {goal.y:g}")
        if not self.bumped:
            self.bumped = True
            threading.Thread(target=self.bump, daemon=True).start()
        if goal.x == 99:
            return  # never answered: the action times out
        if goal.x == 98:
            reply = json.dumps({"place": "nowhere"})  # the key "room" is missing
        elif goal.x == 97:
            reply = "arrived, more or less"  # not JSON
        else:
            reply = json.dumps({"room": ROOMS.get((goal.x, goal.y), "unknown")})
        time.sleep(0.05)  # driving
        self.arrived.publish(String(reply))

    def bump(self):
        """On its own thread: a goal's reply must not wait for the bumper's subscriber."""
        self.publish_when_connected(self.bumper, Point(1.5, -0.5, 0.0))
        self.log("bump 1.5 -0.5")

    def on_say(self, message):
        self.log(f"say {message.data}")
        if message.data.startswith("Here is your"):
            self.handed_over += 1
            if self.handed_over == len(self.orders):
                self.publish_when_connected(self.shift_over, Empty())
                self.log("shift over")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--log", required=True, help="file to append the seen requests to")
    parser.add_argument("--orders", default="coffee:office,tea:lab",
                        help="ITEM:ROOM,... published after the battery is read")
    args, _ros_arguments = parser.parse_known_args()
    orders = [tuple(pair.split(":", 1)) for pair in args.orders.split(",") if pair]
    rospy.init_node("mock_robot")
    MockRobot(args.log, orders)
    rospy.spin()


if __name__ == "__main__":
    main()
