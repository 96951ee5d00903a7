#!/bin/sh
# Makes a throw-away DDS Security setup for the bridge tests, with openssl:
#   ca.pem/ca.key            identity CA and permissions CA (one CA for both)
#   server, client, reader   identities signed by the CA (reader may only subscribe)
#   rogue                    an identity from a CA nobody trusts
#   governance.p7s           signed: no unauthenticated participants, access control on all topics
#   permissions.p7s          signed: who may publish and subscribe what on domain DOMAIN
# usage: make_security_documents.sh OUT_DIR DOMAIN
set -eu
out="$1"
domain="$2"
mkdir -p "$out"
cd "$out"

key() { openssl ecparam -name prime256v1 -genkey -noout -out "$1.key"; }
subject() { echo "/C=NL/O=Strata Test/CN=$1"; }

key ca
openssl req -x509 -new -key ca.key -sha256 -days 2 -subj "$(subject strata-test-ca)" -out ca.pem
key rogue_ca
openssl req -x509 -new -key rogue_ca.key -sha256 -days 2 -subj "$(subject rogue-ca)" -out rogue_ca.pem

identity() {  # name signing_ca
  key "$1"
  openssl req -new -key "$1.key" -subj "$(subject "$1")" -out "$1.csr"
  openssl x509 -req -in "$1.csr" -CA "$2.pem" -CAkey "$2.key" -CAcreateserial -sha256 -days 2 -out "$1.pem"
}
identity server ca
identity client ca
identity reader ca
identity rogue rogue_ca

cat > governance.xml <<XML
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains><id>$domain</id></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
XML

topics() { for t in "$@"; do printf '<topic>%s</topic>' "$t"; done; }
answers="$(topics rt/strata/result rt/strata/status rt/strata/pose rt/cmd_vel)"
commands="$(topics rt/strata/command rt/strata/request)"
server_topic="$(topics rt/strata/server)"  # each server announces itself there; clients watch it
grant() {  # name publish-topics subscribe-topics
  cat <<XML
    <grant name="$1">
      <subject_name>CN=$1,O=Strata Test,C=NL</subject_name>
      <validity><not_before>2020-01-01T00:00:00</not_before><not_after>2100-01-01T00:00:00</not_after></validity>
      <allow_rule>
        <domains><id>$domain</id></domains>
        <publish><topics>$2</topics></publish>
        <subscribe><topics>$3</topics></subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
XML
}
{
  echo '<?xml version="1.0" encoding="UTF-8"?>'
  echo '<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">'
  echo '  <permissions>'
  grant server "$answers$server_topic" "$commands$server_topic"
  grant client "$commands" "$answers$server_topic"
  grant reader "" "$answers$server_topic"
  grant rogue "$commands" "$answers$server_topic"
  echo '  </permissions>'
  echo '</dds>'
} > permissions.xml

sign() { openssl smime -sign -in "$1.xml" -text -out "$1.p7s" -signer ca.pem -inkey ca.key -outform SMIME; }
sign governance
sign permissions
