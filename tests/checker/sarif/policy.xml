<?xml version="1.0" encoding="utf-8"?>
<!-- Settings of Microsoft's SARIF validator for the checker tests: rule SARIF2006 would send an
     HTTP request for every URI in the log, and the tests must not need the network. -->
<Properties>
  <Properties Key="SARIF2006.UrisShouldBeReachable.Options">
    <Property Key="RuleEnabled" Value="Disabled" />
  </Properties>
</Properties>
