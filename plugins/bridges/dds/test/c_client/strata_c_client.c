/* A client of the Strata bridge built only from the IDL (idlc's C output) and Cyclone's C API,
 * without any Strata library: what an outside team would write from interfaces/idl alone.
 *
 * usage: strata_c_client DOMAIN GOAL    (network configuration from CYCLONEDDS_URI)
 * Sends GOAL as a formal-goal CommandRequest, prints every status and result about it, and exits
 * 0 when the final result is "succeeded", 1 when it is another final status, 3 on timeout.
 *
 * Every status is printed once and in order: statuses carry their place in the command's list
 * (`sequence_number`), and each result lists the command's statuses so far. A status reader can
 * miss a command's first statuses (DDS matches the server's status writer with this reader on
 * its own, maybe only after the request arrived), so a status past a gap waits for the next
 * result. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dds/dds.h"
#include "strata_msgs.h"

#define MAX_SAMPLES 16

static dds_entity_t make_topic(dds_entity_t participant, const dds_topic_descriptor_t* descriptor,
                               const char* name) {
  const dds_entity_t topic = dds_create_topic(participant, descriptor, name, NULL, NULL);
  if (topic < 0) {
    fprintf(stderr, "cannot create topic %s: %s\n", name, dds_strretcode(topic));
    exit(2);
  }
  return topic;
}

static int is_final(const uint8_t status) {
  return status == strata_msgs_msg_CommandStatus_Constants_REJECTED ||
         status == strata_msgs_msg_CommandStatus_Constants_SUCCEEDED ||
         status == strata_msgs_msg_CommandStatus_Constants_FAILED ||
         status == strata_msgs_msg_CommandStatus_Constants_PREEMPTED;
}

int main(int argc, char** argv) {
  if (argc != 3) {
    fprintf(stderr, "usage: %s DOMAIN GOAL\n", argv[0]);
    return 2;
  }
  const dds_domainid_t domain = (dds_domainid_t)atoi(argv[1]);
  const dds_entity_t participant = dds_create_participant(domain, NULL, NULL);
  if (participant < 0) {
    fprintf(stderr, "cannot create participant: %s\n", dds_strretcode(participant));
    return 2;
  }
  /* ROS 2's default QoS: reliable, volatile, keep-last 10. */
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
  dds_qset_durability(qos, DDS_DURABILITY_VOLATILE);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 10);
  const dds_entity_t writer = dds_create_writer(
      participant, make_topic(participant, &strata_msgs_msg_dds__CommandRequest__desc, "rt/strata/request"), qos,
      NULL);
  const dds_entity_t results = dds_create_reader(
      participant, make_topic(participant, &strata_msgs_msg_dds__CommandResult__desc, "rt/strata/result"), qos, NULL);
  const dds_entity_t statuses = dds_create_reader(
      participant, make_topic(participant, &strata_msgs_msg_dds__CommandStatus__desc, "rt/strata/status"), qos, NULL);
  dds_delete_qos(qos);
  if (writer < 0 || results < 0 || statuses < 0) {
    fprintf(stderr, "cannot create endpoints\n");
    return 2;
  }

  /* Wait for the server's endpoints (up to 20 s). */
  for (int i = 0; i < 2000; ++i) {
    dds_publication_matched_status_t pub;
    dds_subscription_matched_status_t res;
    dds_subscription_matched_status_t sta;
    dds_get_publication_matched_status(writer, &pub);
    dds_get_subscription_matched_status(results, &res);
    dds_get_subscription_matched_status(statuses, &sta);
    if (pub.current_count > 0 && res.current_count > 0 && sta.current_count > 0) break;
    dds_sleepfor(DDS_MSECS(10));
  }

  strata_msgs_msg_dds__CommandRequest_ request;
  memset(&request, 0, sizeof request);
  request.id = "c-client-1";
  request.text = argv[2];
  request.is_goal = true;
  request.client = "strata_c_client";

  void* samples[MAX_SAMPLES];
  dds_sample_info_t infos[MAX_SAMPLES];
  int heard = 0;
  uint32_t next_status = 0;     /* statuses before this one are printed */
  int results_printed[8] = {0}; /* by status code: a resend's answer repeats a result */
  for (int tick = 0; tick < 600; ++tick) { /* 600 x 100 ms */
    /* The server answers a repeated id with what it last said, so resending until heard is safe. */
    if (!heard && tick % 5 == 0) dds_write(writer, &request);
    dds_sleepfor(DDS_MSECS(100));
    /* Results first: a result lists the statuses before it, later ones follow it. */
    int finished = -1;
    memset(samples, 0, sizeof samples);
    dds_return_t count = dds_take(results, samples, infos, MAX_SAMPLES, MAX_SAMPLES);
    for (dds_return_t i = 0; i < count; ++i) {
      const strata_msgs_msg_dds__CommandResult_* result = samples[i];
      if (!infos[i].valid_data || strcmp(result->id, request.id) != 0) continue;
      heard = 1;
      for (uint32_t k = 0; k < result->statuses._length; ++k) {
        const strata_msgs_msg_dds__CommandStatus_* listed = &result->statuses._buffer[k];
        if (listed->sequence_number < next_status) continue;
        printf("status %s %s\n", listed->status_name, listed->message);
        next_status = listed->sequence_number + 1;
      }
      if (result->status < 8 && results_printed[result->status]++) continue;
      printf("result %s level=%s grounded=%s steps=%d\n", result->status_name, result->level, result->grounded,
             result->steps);
      if (is_final(result->status)) finished = result->status == strata_msgs_msg_CommandStatus_Constants_SUCCEEDED;
    }
    if (count > 0) dds_return_loan(results, samples, count);
    memset(samples, 0, sizeof samples);
    count = dds_take(statuses, samples, infos, MAX_SAMPLES, MAX_SAMPLES);
    for (dds_return_t i = 0; i < count; ++i) {
      const strata_msgs_msg_dds__CommandStatus_* status = samples[i];
      if (!infos[i].valid_data || strcmp(status->id, request.id) != 0) continue;
      heard = 1;
      if (status->sequence_number != next_status) continue; /* a repeat, or past a gap */
      printf("status %s %s\n", status->status_name, status->message);
      ++next_status;
    }
    if (count > 0) dds_return_loan(statuses, samples, count);
    fflush(stdout);
    if (finished >= 0) {
      dds_delete(participant);
      return finished ? 0 : 1;
    }
  }
  dds_delete(participant);
  fprintf(stderr, "no final result within 60 s\n");
  return 3;
}
