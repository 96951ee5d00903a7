// A real `strata serve --foxglove` on loopback, seen through the Foxglove project's own client:
// the advertised channels and schemas, the map and pose messages decode, a command published on
// /strata/command is executed, a client that never reads does not hold the robot up, and the
// session's --record file is complete after a stop.
import assert from "node:assert/strict";
import { mkdtempSync, readdirSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { test } from "node:test";
import { McapIndexedReader } from "@mcap/core";
import { connectStalledClient, connectViewer, exited, fileReadable, freePort, sourceDir, startStrata, waitFor } from "./support.mjs";

const world = join(sourceDir, "plugins/bridges/foxglove/test/worlds/foxglove_goals.yaml");

function publishCommand(viewer, command) {
  if (viewer.commandChannel === undefined) {
    viewer.commandChannel = viewer.client.advertise({ topic: "/strata/command", encoding: "json", schemaName: "strata.Command" });
  }
  viewer.client.sendMessage(viewer.commandChannel, new TextEncoder().encode(JSON.stringify(command)));
}

// The final result: the server also answers a command's grounding with a result ("grounded").
function resultOf(viewer, id) {
  return viewer.received("/strata/command_log").map((m) => m.message)
    .find((entry) => entry.kind === "result" && entry.id === id && entry.status !== "grounded");
}

async function runGoal(viewer, id, goal) {
  const started = Date.now();
  publishCommand(viewer, { id, text: goal, is_goal: true });
  const result = await waitFor(`the result of ${id}`, () => resultOf(viewer, id), 120000);
  return { result, seconds: (Date.now() - started) / 1000 };
}

test("strata serve --foxglove: channels, map, pose, commands, a stalled client, the recording", async () => {
  const port = await freePort();
  const folder = mkdtempSync(join(tmpdir(), "strata-serve-record-"));
  const domain = String(100 + (process.pid % 100));
  const { child, ready } = startStrata(["serve", world, "--foxglove", `127.0.0.1:${port}`, "--domain", domain, "--record", folder]);
  await ready;
  let stalled;
  try {
    const viewer = await connectViewer(port);
    assert.ok(viewer.serverInfo.capabilities.includes("clientPublish"));
    const schemaOf = (topic) => viewer.channels.get(topic)?.schemaName;
    assert.equal(schemaOf("/strata/map"), "foxglove.SceneUpdate");
    assert.equal(schemaOf("/strata/pose"), "foxglove.PoseInFrame");
    assert.equal(schemaOf("/tf"), "foxglove.FrameTransform");
    assert.equal(schemaOf("/strata/plan"), "foxglove.SceneUpdate");
    assert.equal(schemaOf("/strata/command_log"), "strata.CommandLog");

    // The map was published before this client came: it gets the latest on subscribing.
    const map = await waitFor("the map", () => viewer.received("/strata/map")[0]?.message);
    const entity = map.entities[0];
    assert.equal(entity.frame_id, "map");
    const labels = entity.texts.map((t) => t.text);
    for (const name of ["room0 (red)", "room1 (green)", "room2 (blue)", "block0 red chair"]) assert.ok(labels.includes(name), `label ${name}`);
    assert.ok(entity.cubes.length > 3 + 2, "rooms, doors and wall cells as cubes");

    // A command from this client goes through the server's queue and is executed.
    const first = await runGoal(viewer, "fox-1", "L1 agentInRegion agent0 room1");
    assert.equal(first.result.status, "succeeded", JSON.stringify(first.result));
    assert.equal(first.result.goals[0].reached, true);
    const poses = viewer.received("/strata/pose");
    assert.ok(poses.length > 0, "poses arrived");
    const last = poses.at(-1).message.pose.position;
    assert.ok(Number.isFinite(last.x) && Number.isFinite(last.y));
    assert.ok(viewer.received("/strata/plan")[0].message.entities[0].lines[0].points.length > 1, "the plan as a line");
    assert.ok(viewer.received("/strata/primitive").length > 0, "the current primitive");
    const statuses = viewer.received("/strata/command_log").map((m) => m.message).filter((e) => e.id === "fox-1").map((e) => e.status);
    assert.ok(statuses.includes("executing"), `statuses: ${statuses}`);

    // A bad command is refused with the reason in the command log.
    publishCommand(viewer, { words: "no text field" });
    await waitFor("the refusal", () => viewer.received("/strata/command_log").some((m) => m.message.status === "rejected"));

    // A client that subscribes to everything and never reads: the run takes about as long.
    const baseline = await runGoal(viewer, "fox-2", "L1 agentInRegion agent0 room0");
    stalled = await connectStalledClient(port, [...viewer.channels.values()].map((c) => c.id));
    const withStalled = await runGoal(viewer, "fox-3", "L1 agentInRegion agent0 room1");
    console.log(`run time ${baseline.seconds.toFixed(3)} s without, ${withStalled.seconds.toFixed(3)} s with a client that never reads`);
    assert.equal(withStalled.result.status, "succeeded");
    assert.ok(withStalled.seconds < baseline.seconds * 3 + 5, "a stalled client must not hold the robot up");
    viewer.close();
  } finally {
    stalled?.destroy();
    child.kill("SIGTERM");
  }
  assert.equal(await exited(child), 0, child.stderrText);

  const files = readdirSync(folder);
  assert.equal(files.length, 1, `one recording, got ${files}`);
  assert.match(files[0], /^serve-\d{8}T\d{6}Z\.mcap$/);
  const readable = await fileReadable(join(folder, files[0]));
  const reader = await McapIndexedReader.Initialize({ readable });
  const log = [];
  for await (const message of reader.readMessages({ topics: ["/strata/command_log"] })) log.push(JSON.parse(new TextDecoder().decode(message.data)));
  const ids = log.filter((e) => e.kind === "result" && e.status === "succeeded").map((e) => e.id);
  for (const id of ["fox-1", "fox-2", "fox-3"]) assert.ok(ids.includes(id), `recording holds the result of ${id}`);
  await readable.handle.close();
});
