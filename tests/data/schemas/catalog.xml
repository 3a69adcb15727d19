<?xml version="1.0"?>
<!-- OASIS catalog for the schemas beside it (written for this project): the web3d.org
     specification URLs resolve to these local copies, so xmllint needs no network. -->
<catalog xmlns="urn:oasis:names:tc:entity:xmlns:xml:catalog" prefer="public">
  <rewriteSystem systemIdStartString="http://www.web3d.org/specifications/" rewritePrefix="./"/>
  <rewriteSystem systemIdStartString="https://www.web3d.org/specifications/" rewritePrefix="./"/>
  <rewriteURI uriStartString="http://www.web3d.org/specifications/" rewritePrefix="./"/>
  <rewriteURI uriStartString="https://www.web3d.org/specifications/" rewritePrefix="./"/>
</catalog>
